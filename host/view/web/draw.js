// The field and everything on it, drawn from one frame (team frame: our goal at -x,
// metres). The camera maps metres to canvas pixels; flip shows the other side's view.
"use strict";

const COLORS = { yellow: "#ffd400", blue: "#2a7fff", ball: "#ff7a00", line: "#f4f4f4", route: "#00e5ff",
                 target: "#ff4df0", intercept: "#ff3030", shootcut: "#ff9d00", passcut: "#c080ff" };
const ROBOT_RADIUS_M = 0.09;

class Camera {
  constructor(canvas) { this.canvas = canvas; this.flip = false; this.fitted = null; this.reset(); }
  reset() { this.zoom = 1; this.panX = 0; this.panY = 0; }
  // Fits the field with its boundary into the canvas (before zoom and pan).
  fit(field) {
    const l = field.length_m + 2 * field.boundary_width_m, w = field.width_m + 2 * field.boundary_width_m;
    this.fitted = Math.min(this.canvas.width / l, this.canvas.height / w) * 0.98;
  }
  get scale() { return (this.fitted || 60) * this.zoom; }
  toScreen(x, y) {
    const s = this.flip ? -1 : 1;
    return [this.canvas.width / 2 + this.panX + s * x * this.scale, this.canvas.height / 2 + this.panY - s * y * this.scale];
  }
  toWorld(px, py) {
    const s = this.flip ? -1 : 1;
    return [s * (px - this.canvas.width / 2 - this.panX) / this.scale, -s * (py - this.canvas.height / 2 - this.panY) / this.scale];
  }
  // Screen angle of a team-frame heading (y points down on the canvas).
  angle(theta) { return -(this.flip ? theta + Math.PI : theta); }
  zoomAt(px, py, factor) {
    const [wx, wy] = this.toWorld(px, py);
    this.zoom = Math.min(40, Math.max(0.3, this.zoom * factor));
    const [nx, ny] = this.toScreen(wx, wy);
    this.panX += px - nx; this.panY += py - ny;
  }
}

function line(ctx, cam, a, b) {
  const [x1, y1] = cam.toScreen(a[0], a[1]), [x2, y2] = cam.toScreen(b[0], b[1]);
  ctx.beginPath(); ctx.moveTo(x1, y1); ctx.lineTo(x2, y2); ctx.stroke();
}

function rect(ctx, cam, x0, y0, x1, y1) {
  const [ax, ay] = cam.toScreen(x0, y0), [bx, by] = cam.toScreen(x1, y1);
  ctx.strokeRect(Math.min(ax, bx), Math.min(ay, by), Math.abs(bx - ax), Math.abs(by - ay));
}

// From the geometry the vision sent: its lines and arcs when it sent them, else the sizes.
function drawField(ctx, cam, f) {
  ctx.strokeStyle = COLORS.line; ctx.lineWidth = Math.max(2, (f.line_thickness_m || 0.01) * cam.scale);
  const L = f.length_m / 2, W = f.width_m / 2;
  if (f.markings && (f.markings.lines.length || f.markings.arcs.length)) {
    for (const l of f.markings.lines) line(ctx, cam, l.p1_m, l.p2_m);
    for (const a of f.markings.arcs) {
      const [cx, cy] = cam.toScreen(a.center_m[0], a.center_m[1]);
      ctx.beginPath();
      // Counter-clockwise in the field is clockwise on the canvas (y down); flipped adds pi.
      const off = cam.flip ? Math.PI : 0;
      ctx.arc(cx, cy, a.radius_m * cam.scale, -(a.a1_rad + off), -(a.a2_rad + off), true);
      ctx.stroke();
    }
  } else {
    rect(ctx, cam, -L, -W, L, W);
    line(ctx, cam, [0, -W], [0, W]);
    line(ctx, cam, [-L, 0], [L, 0]);
    const [cx, cy] = cam.toScreen(0, 0);
    ctx.beginPath(); ctx.arc(cx, cy, f.center_circle_radius_m * cam.scale, 0, 2 * Math.PI); ctx.stroke();
    const d = f.penalty_area_depth_m, pw = f.penalty_area_width_m / 2;
    rect(ctx, cam, -L, -pw, -L + d, pw);
    rect(ctx, cam, L - d, -pw, L, pw);
  }
  // Goals, behind the goal lines: ours (-x) is drawn in our colour's tint by the caller's legend.
  const gw = f.goal_width_m / 2, gd = f.goal_depth_m;
  ctx.lineWidth = Math.max(2, 0.02 * cam.scale);
  ctx.strokeStyle = "#ffffff";
  for (const s of [-1, 1]) {
    line(ctx, cam, [s * L, -gw], [s * (L + gd), -gw]);
    line(ctx, cam, [s * (L + gd), -gw], [s * (L + gd), gw]);
    line(ctx, cam, [s * (L + gd), gw], [s * L, gw]);
  }
}

function drawRobot(ctx, cam, r, color, label, faint) {
  const [x, y] = cam.toScreen(r.pos_m[0], r.pos_m[1]);
  const rad = Math.max(4, ROBOT_RADIUS_M * cam.scale);
  ctx.globalAlpha = faint ? 0.35 : 1;
  ctx.beginPath(); ctx.arc(x, y, rad, 0, 2 * Math.PI);
  if (faint) { ctx.strokeStyle = color; ctx.lineWidth = 1; ctx.stroke(); } else { ctx.fillStyle = color; ctx.fill(); }
  if (r.theta_rad !== null && r.theta_rad !== undefined) {
    const a = cam.angle(r.theta_rad);
    ctx.strokeStyle = faint ? color : "#000"; ctx.lineWidth = faint ? 1 : 2;
    ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(x + Math.cos(a) * rad, y + Math.sin(a) * rad); ctx.stroke();
  }
  if (!faint) {
    ctx.fillStyle = "#000"; ctx.font = `bold ${Math.max(9, rad)}px sans-serif`;
    ctx.textAlign = "center"; ctx.textBaseline = "middle";
    ctx.fillText(String(r.id), x - Math.cos(cam.angle(r.theta_rad || 0)) * rad * 0.35, y - Math.sin(cam.angle(r.theta_rad || 0)) * rad * 0.35);
    if (label) { ctx.fillStyle = "#fff"; ctx.font = "11px sans-serif"; ctx.fillText(label, x, y + rad + 8); }
  }
  ctx.globalAlpha = 1;
}

function drawBall(ctx, cam, b, faint) {
  const [x, y] = cam.toScreen(b.pos_m[0], b.pos_m[1]);
  ctx.globalAlpha = faint ? 0.4 : 1;
  ctx.beginPath(); ctx.arc(x, y, Math.max(faint ? 2 : 4, 0.0215 * cam.scale), 0, 2 * Math.PI);
  ctx.fillStyle = COLORS.ball;
  if (faint) { ctx.strokeStyle = COLORS.ball; ctx.stroke(); } else ctx.fill();
  if (!faint && b.vel_mps) {  // velocity: where it is in 0.5 s at this speed
    ctx.strokeStyle = COLORS.ball; ctx.lineWidth = 2;
    line(ctx, cam, b.pos_m, [b.pos_m[0] + b.vel_mps[0] * 0.5, b.pos_m[1] + b.vel_mps[1] * 0.5]);
  }
  ctx.globalAlpha = 1;
}

// A chipped ball in flight: a dashed line from its floor point to where it lands, and a
// ring there with the ball's height beside it.
function drawLanding(ctx, cam, b) {
  const [x, y] = cam.toScreen(b.landing_m[0], b.landing_m[1]);
  ctx.strokeStyle = COLORS.ball; ctx.lineWidth = 1.5; ctx.setLineDash([5, 4]);
  line(ctx, cam, b.pos_m, b.landing_m);
  ctx.setLineDash([]); ctx.lineWidth = 2;
  ctx.beginPath(); ctx.arc(x, y, Math.max(6, 0.06 * cam.scale), 0, 2 * Math.PI); ctx.stroke();
  ctx.fillStyle = COLORS.ball; ctx.font = "11px sans-serif";
  ctx.fillText(`${(b.height_m * 100).toFixed(0)} cm`, x + 9, y - 9);
}

function cross(ctx, cam, p, size, color) {
  const [x, y] = cam.toScreen(p[0], p[1]);
  ctx.strokeStyle = color; ctx.lineWidth = 2; ctx.beginPath();
  ctx.moveTo(x - size, y - size); ctx.lineTo(x + size, y + size); ctx.moveTo(x - size, y + size); ctx.lineTo(x + size, y - size);
  ctx.stroke();
}

// What the soccer module decided: routes and targets, intercept points, ShootCut / PassCut lines.
function drawDecision(ctx, cam, debug) {
  ctx.lineWidth = 1.5;
  for (const r of debug.robots) {
    if (r.route_m.length > 1) {
      ctx.strokeStyle = COLORS.route; ctx.beginPath();
      r.route_m.forEach((p, i) => { const [x, y] = cam.toScreen(p[0], p[1]); if (i) ctx.lineTo(x, y); else ctx.moveTo(x, y); });
      ctx.stroke();
    }
    if (r.target_m) cross(ctx, cam, r.target_m, 5, COLORS.target);
  }
  ctx.setLineDash([6, 4]);
  for (const m of debug.marks) {
    ctx.strokeStyle = m.kind === "ShootCut" ? COLORS.shootcut : COLORS.passcut; ctx.lineWidth = 1.5;
    line(ctx, cam, m.anchor_m, m.threat_m);
    const [x, y] = cam.toScreen(m.target_m[0], m.target_m[1]);
    ctx.beginPath(); ctx.arc(x, y, 4, 0, 2 * Math.PI); ctx.stroke();
  }
  ctx.setLineDash([]);
  for (const i of debug.intercepts) {
    const [x, y] = cam.toScreen(i.meet_m[0], i.meet_m[1]);
    ctx.fillStyle = COLORS.intercept; ctx.beginPath();
    ctx.moveTo(x, y - 6); ctx.lineTo(x + 6, y); ctx.lineTo(x, y + 6); ctx.lineTo(x - 6, y); ctx.closePath(); ctx.fill();
  }
}

// Per-robot telemetry beside each robot of ours: the capacitor's charge (a bar, full at the
// wire's 255 V), the ball sensed (a white dot at its front), faults (a red ring), an old
// report (grey bar). A simulator reports no capacitor or faults: no bar, no ring; and its
// reports come when something changes, so their age is no sign of a silent robot.
function drawTelemetry(ctx, cam, robot, t) {
  const [x, y] = cam.toScreen(robot.pos_m[0], robot.pos_m[1]);
  const rad = Math.max(4, ROBOT_RADIUS_M * cam.scale), w = 2 * rad;
  if (t.capacitor_V !== null && t.capacitor_V !== undefined) {
    ctx.fillStyle = "#000"; ctx.fillRect(x - rad, y - rad - 6, w, 4);
    ctx.fillStyle = t.age_s > 0.5 ? "#888" : "#ff7a00"; ctx.fillRect(x - rad, y - rad - 6, w * Math.min(1, t.capacitor_V / 255), 4);
  }
  if (t.faults) { ctx.strokeStyle = "#ff2020"; ctx.lineWidth = 2; ctx.beginPath(); ctx.arc(x, y, rad + 3, 0, 2 * Math.PI); ctx.stroke(); }
  if (t.ball_sensed) {
    const a = cam.angle(robot.theta_rad || 0);
    ctx.fillStyle = "#fff"; ctx.beginPath(); ctx.arc(x + Math.cos(a) * rad, y + Math.sin(a) * rad, 3, 0, 2 * Math.PI); ctx.fill();
  }
}

function drawFrame(ctx, cam, frame) {
  const s = frame.snapshot;
  ctx.fillStyle = "#1d6b2b"; ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
  if (!cam.fitted) cam.fit(s.field);
  drawField(ctx, cam, s.field);
  const ours = s.our_color, theirs = ours === "yellow" ? "blue" : "yellow";
  const det = s.detections;
  for (const r of det.ours) drawRobot(ctx, cam, r, COLORS[ours], null, true);
  for (const r of det.theirs) drawRobot(ctx, cam, r, COLORS[theirs], null, true);
  for (const b of det.balls) drawBall(ctx, cam, b, true);
  const debug = frame.decision ? frame.decision.debug : null;
  if (debug) drawDecision(ctx, cam, debug);
  const roles = new Map(debug ? debug.robots.map((r) => [r.id, r.role]) : []);
  for (const r of s.theirs) drawRobot(ctx, cam, r, COLORS[theirs], null, false);
  const telemetry = new Map(s.telemetry.map((t) => [t.id, t]));
  for (const r of s.ours) {
    drawRobot(ctx, cam, r, COLORS[ours], roles.get(r.id) || null, false);
    if (telemetry.has(r.id)) drawTelemetry(ctx, cam, r, telemetry.get(r.id));
  }
  if (s.ball && s.ball.landing_m) drawLanding(ctx, cam, s.ball);
  if (s.ball) drawBall(ctx, cam, s.ball, false);
}

// Where a dragged ball or robot would go (an outline, until the host has moved it).
function drawPlacing(ctx, cam, placing, at) {
  const [x, y] = cam.toScreen(at[0], at[1]);
  const rad = placing.ball ? Math.max(4, 0.0215 * cam.scale) : Math.max(4, ROBOT_RADIUS_M * cam.scale);
  ctx.strokeStyle = placing.ball ? COLORS.ball : COLORS[placing.team]; ctx.lineWidth = 2; ctx.setLineDash([4, 3]);
  ctx.beginPath(); ctx.arc(x, y, rad + 2, 0, 2 * Math.PI); ctx.stroke();
  ctx.setLineDash([]);
}
