// The page: frames from the host (Server-Sent Events), drawn on every animation frame;
// settings back to the host (POST /api/settings). window.rdView is for people at the
// console and for the browser tests: the latest frame, frames and draws counted, where a
// field point is on the page.
"use strict";

const canvas = document.getElementById("field");
const ctx = canvas.getContext("2d");
const camera = new Camera(canvas);
const $ = (id) => document.getElementById(id);

const plots = {
  velocity: new Plot($("plot_velocity"), "velocity, robot frame", "m/s", [
    { name: "cmd vx", color: "#ffd400" }, { name: "meas vx", color: "#ffd400", dash: [4, 3] },
    { name: "cmd vy", color: "#00e5ff" }, { name: "meas vy", color: "#00e5ff", dash: [4, 3] }], 5),
  capacitor: new Plot($("plot_capacitor"), "capacitor", "V", [{ name: "capacitor", color: "#ff7a00" }], 10),
  ball: new Plot($("plot_ball"), "ball speed", "m/s", [{ name: "speed", color: "#ff7a00" }], 10),
};

const state = { frame: null, messages: 0, draws: 0, drawMs: 0, fps: 0, selected: null, lastSeq: null, connected: false };
window.rdView = {
  state, camera,
  // Page (CSS pixel) coordinates of a team-frame point, for a test's screenshot.
  pagePoint(x, y) {
    const [px, py] = camera.toScreen(x, y), r = canvas.getBoundingClientRect();
    return [r.left + px * r.width / canvas.width, r.top + py * r.height / canvas.height];
  },
};

function send(settings) {
  return fetch("/api/settings", { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(settings) })
    .then((r) => r.json().then((body) => { $("refused").textContent = r.ok ? "" : body.error; }))
    .catch(() => { $("refused").textContent = "the host does not answer"; });
}

function fmtTime(us) {
  if (us === null || us === undefined) return "-";
  const s = Math.round(us / 1e6), m = Math.floor(Math.abs(s) / 60);
  return `${s < 0 ? "-" : ""}${m}:${String(Math.abs(s) % 60).padStart(2, "0")}`;
}

function showReferee(s) {
  const ref = s.referee, msg = ref.last_message;
  $("referee").textContent = `${ref.game.phase}${ref.game.team ? " (" + ref.game.team + ")" : ""}` +
    (msg ? ` · ${msg.command} · ${msg.stage} ${fmtTime(msg.stage_time_left_us)}` : "");
  $("score").textContent = msg ? `${msg.yellow.name || "yellow"} ${msg.yellow.score} : ${msg.blue.score} ${msg.blue.name || "blue"}` : "no referee";
}

function showStatus(f) {
  const st = f.status, s = f.snapshot;
  $("source").textContent = s ? `${st.source} #${s.sequence}` : `${st.source}: no frame yet`;
  if (s) showReferee(s);
  const d = f.decision;
  $("play").textContent = d ? `play ${d.debug.play} (${d.debug.play_reason})` : "no controller";
  const focused = document.activeElement;
  if (focused !== $("team_color")) $("team_color").value = st.our_color;
  if (focused !== $("max_robots")) $("max_robots").value = st.max_robots ? String(st.max_robots) : "";
  const lock = $("play_lock");
  if (lock.options.length !== st.plays.length + 1) {
    lock.length = 1;
    for (const p of st.plays) lock.add(new Option(p, p));
  }
  if (focused !== lock) lock.value = st.play_lock || "";
  if (st.last_refused) $("refused").textContent = st.last_refused;
  const tl = f.timeline, sim = isSimulation(f);
  $("playback").hidden = !tl;
  // A simulation: its pace and placing by dragging; it cannot seek.
  $("playback_title").textContent = sim ? "Simulator" : "Replay";
  $("speed_setting").hidden = !sim;
  $("place_hint").hidden = !sim;
  $("timeline").hidden = sim;
  if (sim && focused !== $("speed")) $("speed").value = String(st.speed);
  if (tl) {
    const bar = $("timeline");
    bar.max = String(tl.end_s || 1);
    if (focused !== bar) bar.value = String(tl.t_s);
    $("time").textContent = `${tl.t_s.toFixed(2)} / ${tl.end_s.toFixed(2)} s${tl.paused ? " paused" : ""}${tl.at_end ? " (end)" : ""}`;
  }
}

function isSimulation(f) { return f.status.speed !== null && f.status.speed !== undefined; }

function showRobot(f) {
  const sel = $("robot_id"), ids = f.snapshot.ours.map((r) => r.id);
  for (const t of f.snapshot.telemetry) if (!ids.includes(t.id)) ids.push(t.id);
  ids.sort((a, b) => a - b);
  if (sel.options.length !== ids.length || [...sel.options].some((o, i) => Number(o.value) !== ids[i])) {
    const keep = sel.value;
    sel.length = 0;
    for (const id of ids) sel.add(new Option(String(id), String(id)));
    if (keep !== "" && ids.includes(Number(keep))) sel.value = keep;  // else the first robot
  }
  const id = sel.value === "" ? null : Number(sel.value);
  if (id !== state.selected) { state.selected = id; plots.velocity.clear(); plots.capacitor.clear(); }
  if (id === null) return;
  const t = f.snapshot.t_s;
  const robot = f.snapshot.ours.find((r) => r.id === id);
  const cmd = f.decision ? f.decision.commands.find((c) => c.robot_id === id) : null;
  let mx = null, my = null;
  if (robot && robot.vel_mps) {  // measured (tracker), into the robot's frame
    const c = Math.cos(robot.theta_rad), s = Math.sin(robot.theta_rad);
    mx = c * robot.vel_mps[0] + s * robot.vel_mps[1]; my = -s * robot.vel_mps[0] + c * robot.vel_mps[1];
  }
  plots.velocity.add(t, [cmd ? cmd.vx_mps : null, mx, cmd ? cmd.vy_mps : null, my]);
  const tel = f.snapshot.telemetry.find((x) => x.id === id);
  plots.capacitor.add(t, [tel ? tel.capacitor_V : null]);
  const rows = tel ? telemetryRows(tel) : [["telemetry", "none"]];
  const role = f.decision ? f.decision.debug.robots.find((r) => r.id === id) : null;
  if (role) rows.unshift(["role", `${role.role || "-"} / ${role.skill}`]);
  $("telemetry").innerHTML = rows.map(([k, v]) => `<tr><td>${k}</td><td>${v}</td></tr>`).join("");
}

// A robot reports every field; a simulator only some (the rest null: "-", not made up).
function telemetryRows(tel) {
  const shown = (v, f) => (v === null || v === undefined ? "-" : f(v));
  const kick = tel.last_kick ? `${tel.last_kick.kind}, ${tel.last_kick.age_s.toFixed(1)} s ago` : "-";
  return [["source", tel.source], ["capacitor", shown(tel.capacitor_V, (v) => `${v.toFixed(1)} V`)],
    ["battery", shown(tel.battery_V, (v) => `${v.toFixed(2)} V`)], ["ball sensed", shown(tel.ball_sensed, (v) => (v ? "yes" : "no"))],
    ["kicker", shown(tel.kicker_state, (v) => v)], ["last kick", kick], ["faults", shown(tel.faults, (v) => `0x${v.toString(16)}`)],
    ["link", shown(tel.link_quality, (v) => `${Math.round(v * 100)} %`)], ["age", `${(tel.age_s * 1000).toFixed(0)} ms`]];
}

function onFrame(f) {
  state.frame = f; state.messages += 1;
  showStatus(f);
  if (!f.snapshot) return;
  showRobot(f);
  const b = f.snapshot.ball;
  plots.ball.add(f.snapshot.t_s, [b ? Math.hypot(b.vel_mps[0], b.vel_mps[1]) : null]);
}

// Frames per second the page keeps, counted over each second of animation frames.
let fpsStart = performance.now(), fpsCount = 0;
function animate(now) {
  if (state.frame && state.frame.snapshot) {
    const t0 = performance.now();
    drawFrame(ctx, camera, state.frame);
    if (drag && drag.placing && drag.moved) drawPlacing(ctx, camera, drag.placing, drag.at);
    for (const p of Object.values(plots)) p.draw();
    state.drawMs = 0.9 * state.drawMs + 0.1 * (performance.now() - t0);
    state.draws += 1;
  }
  fpsCount += 1;
  if (now - fpsStart >= 1000) { state.fps = fpsCount * 1000 / (now - fpsStart); fpsCount = 0; fpsStart = now; }
  requestAnimationFrame(animate);
}
requestAnimationFrame(animate);

const events = new EventSource("/events");
events.onopen = () => { state.connected = true; $("link").textContent = "live"; $("link").className = "good"; };
events.onerror = () => { state.connected = false; $("link").textContent = "reconnecting"; $("link").className = "bad"; };
events.onmessage = (e) => onFrame(JSON.parse(e.data));

// Settings.
$("team_color").onchange = (e) => send({ team_color: e.target.value });
$("max_robots").onchange = (e) => send({ max_robots: Number(e.target.value) });
$("play_lock").onchange = (e) => send({ play_lock: e.target.value || null });
$("pause").onclick = () => send({ playback: "pause" });
$("resume").onclick = () => send({ playback: "resume" });
$("step").onclick = () => send({ playback: "step" });
$("timeline").onchange = (e) => send({ seek_s: Number(e.target.value) });
$("speed").onchange = (e) => send({ speed: Number(e.target.value) });
$("flip").onchange = (e) => { camera.flip = e.target.checked; };
$("reset_view").onclick = () => camera.reset();

// Zoom (wheel, round the pointer); pan (drag the field) or, in a simulation, put the ball or
// a robot somewhere (drag it: the host moves it when the button is let go).
const canvasPoint = (e) => {
  const r = canvas.getBoundingClientRect();
  return [(e.clientX - r.left) * canvas.width / r.width, (e.clientY - r.top) * canvas.height / r.height];
};
canvas.addEventListener("wheel", (e) => {
  e.preventDefault();
  const [px, py] = canvasPoint(e);
  camera.zoomAt(px, py, Math.exp(-e.deltaY * 0.001));
}, { passive: false });

// The ball, else a robot, under a canvas point (a few pixels' slack), or null.
function objectAt(px, py) {
  const s = state.frame && state.frame.snapshot;
  if (!s) return null;
  const [x, y] = camera.toWorld(px, py), slack = 6 / camera.scale;
  const near = (p, r) => Math.hypot(p[0] - x, p[1] - y) <= r + slack;
  if (s.ball && near(s.ball.pos_m, 0.0215)) return { ball: true };
  const theirs = s.our_color === "yellow" ? "blue" : "yellow";
  for (const [robots, team] of [[s.ours, s.our_color], [s.theirs, theirs]]) {
    const r = robots.find((q) => near(q.pos_m, ROBOT_RADIUS_M));
    if (r) return { team, id: r.id, theta_rad: r.theta_rad };
  }
  return null;
}

function place(placing, at) {
  const pos_m = [Number(at[0].toFixed(4)), Number(at[1].toFixed(4))];
  return send(placing.ball ? { place_ball: pos_m } : { place_robot: { team: placing.team, id: placing.id, pos_m } });
}

let drag = null;  // {last: client point, placing: the object dragged or null, at: where it would go, moved}
canvas.addEventListener("mousedown", (e) => {
  const [px, py] = canvasPoint(e);
  const placing = state.frame && isSimulation(state.frame) ? objectAt(px, py) : null;
  drag = { last: [e.clientX, e.clientY], placing, at: camera.toWorld(px, py), moved: false };
  canvas.style.cursor = placing ? "move" : "grabbing";
});
window.addEventListener("mouseup", () => {
  if (drag && drag.placing && drag.moved) place(drag.placing, drag.at);
  drag = null;
  canvas.style.cursor = "grab";
});
window.addEventListener("mousemove", (e) => {
  if (!drag) return;
  drag.moved = true;
  if (drag.placing) {
    drag.at = camera.toWorld(...canvasPoint(e));
  } else {
    camera.panX += e.clientX - drag.last[0]; camera.panY += e.clientY - drag.last[1];
  }
  drag.last = [e.clientX, e.clientY];
});
