# cmake -DEXECUTABLE=exe -DGROUPS=a,b,c -P check_cpputest_groups.cmake
execute_process(COMMAND "${EXECUTABLE}" -lg OUTPUT_VARIABLE listed RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${EXECUTABLE} -lg failed (${rc})")
endif()
# Under ThreadSanitizer, CppUTest's runner allocates through its tracked operator new and
# frees through the runtime's sized delete, so it reports its own objects as leaked right
# after the list (on the same line): not groups.
string(REGEX REPLACE "Memory leak\\(s\\) found\\..*" "" listed "${listed}")
separate_arguments(listed)
string(REPLACE "," ";" registered "${GROUPS}")
list(SORT listed)
list(SORT registered)
if(NOT listed STREQUAL registered)
    message(FATAL_ERROR "CppUTest groups in ${EXECUTABLE}: ${listed}\nregistered with CTest: ${registered}")
endif()
