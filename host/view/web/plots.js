// Plots over the last seconds: one canvas, a few named series of (t, value).
"use strict";

class Plot {
  constructor(canvas, title, unit, series, seconds) {
    this.canvas = canvas; this.ctx = canvas.getContext("2d"); this.title = title; this.unit = unit;
    this.seconds = seconds; this.series = series.map((s) => ({ name: s.name, color: s.color, dash: s.dash || [], points: [] }));
  }
  clear() { for (const s of this.series) s.points = []; }
  add(t, values) {
    values.forEach((v, i) => {
      if (v === null || v === undefined || !Number.isFinite(v)) return;
      const pts = this.series[i].points;
      if (pts.length && t < pts[pts.length - 1][0]) pts.length = 0;  // time went back: a seek, a new log
      pts.push([t, v]);
      while (pts.length && pts[0][0] < t - this.seconds) pts.shift();
    });
  }
  draw() {
    const c = this.ctx, w = this.canvas.width, h = this.canvas.height;
    c.fillStyle = "#111"; c.fillRect(0, 0, w, h);
    let t1 = -Infinity, lo = Infinity, hi = -Infinity;
    for (const s of this.series) for (const [t, v] of s.points) { t1 = Math.max(t1, t); lo = Math.min(lo, v); hi = Math.max(hi, v); }
    c.fillStyle = "#aaa"; c.font = "11px sans-serif"; c.textAlign = "left"; c.textBaseline = "top";
    c.fillText(`${this.title} (${this.unit})`, 4, 2);
    if (!Number.isFinite(t1)) return;
    if (hi - lo < 1e-6) { hi += 0.5; lo -= 0.5; }
    const pad = 16, x = (t) => w - (t1 - t) / this.seconds * w, y = (v) => h - 4 - (v - lo) / (hi - lo) * (h - pad - 8);
    c.fillText(`${hi.toFixed(2)} .. ${lo.toFixed(2)}`, w - 110, 2);
    this.series.forEach((s, k) => {
      c.strokeStyle = s.color; c.setLineDash(s.dash); c.lineWidth = 1.5; c.beginPath();
      s.points.forEach(([t, v], i) => (i ? c.lineTo(x(t), y(v)) : c.moveTo(x(t), y(v))));
      c.stroke();
      c.fillStyle = s.color; c.fillText(s.name, 4 + k * 78, h - 14);
    });
    c.setLineDash([]);
  }
}
