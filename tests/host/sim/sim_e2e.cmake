# rd sim end to end (headless, seeded, short):
#   1. a match against the scripted opponent completes with legal play by us (no STOP
#      speed or distance breach, no robot near the other's defense area while the ball is
#      out of play), and the ball is intercepted and shot at goal by us;
#   2. the same seed and options give the same JSON, on one thread or two;
#   3. the recording replays through rd replay with our telemetry accepted;
#   4. a robot whose radio link is cut stops within its failsafe time: the link is lost
#      250 ms after the last frame, and the firmware ramps its velocity setpoint to zero
#      at its 4 m/s^2 brake (within failsafe + setpoint / 4); the body stops within 1 s.
foreach(var RD WORK PLAYBOOK)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "${var} not set")
    endif()
endforeach()

function(sim name)
    execute_process(COMMAND ${RD} sim --headless --quiet --playbook ${PLAYBOOK} --json ${WORK}/${name}.json ${ARGN}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "rd sim ${ARGN}: exit ${rc}\n${out}\n${err}")
    endif()
    message(STATUS "rd sim ${ARGN}:\n${out}")
    file(READ ${WORK}/${name}.json json)
    set(json "${json}" PARENT_SCOPE)
endfunction()

function(expect json what op limit)
    string(JSON value GET "${json}" ${what})
    if(NOT value ${op} ${limit})
        message(FATAL_ERROR "${what} = ${value}, expected ${op} ${limit}")
    endif()
endfunction()

# 1. Matches (three seeds: how often a shot falls in 40 s depends on the compiler's
#    floating point, so no single seed is relied on for it).
set(match --duration 40 --seed 1 --opponent scripted --team yellow)
set(shots 0)
set(intercepts 0)
foreach(seed 1 4 6)
    if(seed EQUAL 1)
        sim(match1 ${match} --record ${WORK}/match1.log)
        set(first "${json}")
    else()
        sim(match-${seed} --duration 40 --seed ${seed} --opponent scripted --team yellow)
    endif()
    expect("${json}" "simulated_s" GREATER_EQUAL 39.0)
    foreach(rule stop_speed_violations stop_distance_violations defense_area_violations)
        expect("${json}" "yellow;${rule}" EQUAL 0)
    endforeach()
    string(JSON n GET "${json}" yellow shots)
    math(EXPR shots "${shots} + ${n}")
    string(JSON n GET "${json}" yellow intercepts_succeeded)
    math(EXPR intercepts "${intercepts} + ${n}")
endforeach()
if(shots LESS 1 OR intercepts LESS 1)
    message(FATAL_ERROR "in three matches we shot ${shots} times and intercepted ${intercepts} times")
endif()

# 2. Same seed, same JSON.
sim(match2 ${match})
if(NOT first STREQUAL json)
    message(FATAL_ERROR "the same seed gave different results:\n${first}\n${json}")
endif()
# ... whether the two teams' loops (our play book on both sides) run on two threads or one.
sim(self-threads-2 --duration 20 --seed 2 --opponent playbook)
set(two "${json}")
sim(self-threads-1 --duration 20 --seed 2 --opponent playbook --threads 1)
if(NOT two STREQUAL json)
    message(FATAL_ERROR "the teams on two threads played another match than on one:\n${two}\n${json}")
endif()

# 3. The recording replays.
execute_process(COMMAND ${RD} replay ${WORK}/match1.log RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "ours: telemetry [1-9][0-9]* \\(refused 0\\), recorded batches [1-9]")
    message(FATAL_ERROR "rd replay of the recording: exit ${rc}\n${out}\n${err}")
endif()

# 4. A cut link (while the robots take their kickoff places).
sim(cut --duration 20 --seed 5 --cut-link 2@2.2 --cut-link 4@2.6)
foreach(i 0 1)
    expect("${json}" "link_cuts;${i};failsafe_after_s" LESS_EQUAL 0.26)
    string(JSON failsafe GET "${json}" link_cuts ${i} failsafe_after_s)
    string(JSON setpoint GET "${json}" link_cuts ${i} setpoint_at_failsafe_mps)
    string(JSON zero GET "${json}" link_cuts ${i} setpoint_zero_after_s)
    string(JSON stopped GET "${json}" link_cuts ${i} stopped_after_s)
    # Milliseconds, as integers for CMake's math.
    string(REGEX REPLACE "^([0-9]+)\\.([0-9][0-9][0-9]).*" "\\1\\2" failsafe_ms "${failsafe}000")
    string(REGEX REPLACE "^([0-9]+)\\.([0-9][0-9][0-9]).*" "\\1\\2" setpoint_mmps "${setpoint}000")
    string(REGEX REPLACE "^([0-9]+)\\.([0-9][0-9][0-9]).*" "\\1\\2" zero_ms "${zero}000")
    string(REGEX REPLACE "^([0-9]+)\\.([0-9][0-9][0-9]).*" "\\1\\2" stopped_ms "${stopped}000")
    math(EXPR limit_ms "${failsafe_ms} + ${setpoint_mmps} / 4 + 10")
    if(zero_ms GREATER limit_ms OR stopped_ms GREATER 1000)
        message(FATAL_ERROR "cut ${i}: setpoint zero after ${zero} s (limit ${limit_ms} ms), body stopped after ${stopped} s")
    endif()
endforeach()

# 5. rd tournament: two matches as separate processes, aggregated.
execute_process(COMMAND ${RD} tournament --matches 2 --first-seed 7 --out ${WORK}/tournament -- --duration 15
                        --playbook ${PLAYBOOK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
if(NOT rc EQUAL 0 OR NOT out MATCHES "2 matches: won [0-2], drawn [0-2], lost [0-2]; win rate")
    message(FATAL_ERROR "rd tournament: exit ${rc}\n${out}\n${err}")
endif()
file(READ ${WORK}/tournament/summary.json summary)
expect("${summary}" "matches" EQUAL 2)

# 6. Ball placement by the teams (--placement team): the game controller sends
#    BALL_PLACEMENT to our play book, which carries the ball towards the spot; the scripted
#    opponent cannot place, so its free kicks are still placed by the controller.
sim(placement --duration 40 --seed 1 --opponent scripted --team yellow --placement team)
expect("${json}" "yellow;placements;tried" GREATER_EQUAL 1)
expect("${json}" "blue;placements;tried" EQUAL 0)
foreach(rule stop_speed_violations stop_distance_violations defense_area_violations)
    expect("${json}" "yellow;${rule}" EQUAL 0)
endforeach()
