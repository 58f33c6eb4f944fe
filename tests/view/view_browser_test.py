#!/usr/bin/python3
"""The web view in a real headless browser (Debian's chromium and its driver, through
Selenium), against `rd replay --view` on synthetic logs from make_match_log.

  view_browser_test.py CASE --rd RD --make-log MAKE_LOG --playbook DIR --work DIR

CASE:
  page      the page loads from rd with no console errors; the screenshot's pixels show
            the field and a robot where the log put one (saved as WORK/view.png); a chip's
            landing point is drawn as a ring (the page's drawFrame on a frame given one)
  settings  team colour, robot count and play lock changed in the page reach the host and
            change what it does (whose robots it tracks as ours, how many it commands,
            which play it plays)
  playback  a replay paused and stepped from the page advances one frame; a seek moves it
  fps       frames per second the page keeps with 2 x 11 robots and routes drawn (printed)
  field     the field drawn from the geometry's own lines and arcs (a line and an arc the
            log sends, nothing where the sizes alone would draw); zoom (the wheel) and pan
            (a drag) move a robot on the screenshot by the amount expected; flip mirrors it
  sim       rd sim with the view: the match in the page, a play lock from the page
  sim-controls  rd sim paced, paused, stepped and placed from the page: the speed sets the
            rate simulated time goes at, a pause stops it (on the page and on the host's
            own stream), a step moves it one vision frame, the ball and a robot dragged on
            the field are where the simulator's next vision frame sees them (sim-controls.png)
"""
import argparse
import json
import math
import os
import re
import signal
import subprocess
import sys
import time
import urllib.request

from PIL import Image
from selenium import webdriver
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.actions.wheel_input import ScrollOrigin
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select


class Failure(Exception):
    pass


def check(condition, what):
    if not condition:
        raise Failure(what)


def wait_for(what, predicate, timeout_s=15.0):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    raise Failure(f"timed out waiting for {what}")


STARTED = []  # every rd run: each must exit 0 after Ctrl-C (a sanitizer's report fails it)


class Rd:
    """rd replay --view on a free port; the URL read from its stderr."""

    def __init__(self, args, work, name):
        STARTED.append(self)
        self.err_path = os.path.join(work, f"{name}.stderr")
        self.out_path = os.path.join(work, f"{name}.stdout")
        self.err = open(self.err_path, "w")
        self.out = open(self.out_path, "w")
        cmd = ["timeout", "120"] + args + ["--view", "--view-address", "127.0.0.1:0"]
        self.proc = subprocess.Popen(cmd, stdout=self.out, stderr=self.err)
        self.url = wait_for("rd's view URL", self._url, 20)

    def _url(self):
        if self.proc.poll() is not None:
            raise Failure(f"rd exited {self.proc.returncode}: {open(self.err_path).read()}")
        m = re.search(r"view at (http://\S+)", open(self.err_path).read())
        return m.group(1) if m else None

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.err.close()
        self.out.close()
        return self.proc.returncode


def browser(work):
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for a in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--window-size=1300,800", "--force-device-scale-factor=1", f"--user-data-dir={work}/chromium-profile"]:
        options.add_argument(a)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)


def frame(driver):
    return driver.execute_script("return window.rdView && window.rdView.state.frame;")


def console_errors(driver):
    return [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]


def host_frame(rd):
    """The newest frame from rd itself (GET /api/frame), not through the page."""
    with urllib.request.urlopen(rd.url + "api/frame", timeout=5) as r:
        return json.loads(r.read())


def page_point(driver, x, y):
    return driver.execute_script("return window.rdView.pagePoint(arguments[0], arguments[1]);", x, y)


def screenshot(driver, path):
    driver.save_screenshot(path)
    return Image.open(path).convert("RGB")


def is_yellow(p):
    return p[0] > 200 and p[1] > 170 and p[2] < 90


def is_white(p):
    return min(p) > 200


def is_green(p):
    return p[1] > p[0] + 40 and p[1] > p[2] + 40


def blob_centre(image, around, radius, is_color):
    """The centre of the bounding box of is_color pixels within radius px of around."""
    cx, cy = int(round(around[0])), int(round(around[1]))
    xs, ys = [], []
    for y in range(max(0, cy - radius), min(image.height, cy + radius + 1)):
        for x in range(max(0, cx - radius), min(image.width, cx + radius + 1)):
            if is_color(image.getpixel((x, y))):
                xs.append(x)
                ys.append(y)
    if len(xs) < 20:
        return None
    return ((min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2)


def near_line(image, x, y):
    """A line 2 px wide may fall between pixels: the brightest within a pixel of the point."""
    return max((image.getpixel((int(round(x)) + dx, int(round(y)) + dy)) for dx in (-1, 0, 1) for dy in (-1, 0, 1)),
               key=min)


def make_log(args, path, *extra):
    subprocess.run(["timeout", "60", args.make_log, path] + list(extra), check=True, stdout=subprocess.DEVNULL)
    return path


def case_page(args, driver):
    log = make_log(args, os.path.join(args.work, "placed.log"), "4", "--alone", "--place", "yellow,3,2.0,1.0",
                   "--place", "blue,5,-3.0,-2.0", "--telemetry", "200")
    rd = Rd([args.rd, "replay", log], args.work, "page")
    try:
        driver.get(rd.url)
        f = wait_for("a frame with robot 3 tracked and its telemetry",
                     lambda: (lambda f: f if f and any(r["id"] == 3 for r in f["snapshot"]["ours"])
                              and f["snapshot"]["telemetry"] else None)(frame(driver)))
        check(f["snapshot"]["telemetry"][0]["capacitor_V"] == 200, "the capacitor's voltage as sent")
        check(f["snapshot"]["our_color"] == "yellow", "we play yellow")
        time.sleep(0.5)  # a few animation frames drawn
        shot = os.path.join(args.work, "view.png")
        driver.save_screenshot(shot)
        image = Image.open(shot).convert("RGB")
        rgb = lambda x, y: image.getpixel((int(round(x)), int(round(y))))
        # A line 2 px wide may fall between pixels: the brightest within a pixel of the point.
        on_line = lambda x, y: max((rgb(x + dx, y + dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1)), key=min)
        point = lambda x, y: driver.execute_script("return window.rdView.pagePoint(arguments[0], arguments[1]);", x, y)
        scale = driver.execute_script("return window.rdView.camera.scale;")
        # The placed robot, 0.05 m below its centre (clear of its heading line and its id).
        x, y = point(2.0, 1.0)
        r, g, b = rgb(x, y + 0.05 * scale)
        check(r > 200 and g > 170 and b < 90, f"yellow robot at (2, 1) m: pixel {x:.0f},{y:.0f} is {r, g, b}")
        # Its telemetry: the capacitor's bar above it (200 of 255 V: orange from its left end).
        r, g, b = rgb(x - 0.09 * scale + 2, y - 0.09 * scale - 4)
        check(r > 200 and 80 < g < 160 and b < 60, f"robot 3's capacitor bar: {r, g, b}")
        r, g, b = rgb(x + 0.09 * scale - 2, y - 0.09 * scale - 4)
        check(max(r, g, b) < 40, f"robot 3's capacitor bar is not full at its right end: {r, g, b}")
        x, y = point(-3.0, -2.0)
        r, g, b = rgb(x, y + 0.05 * scale)
        check(b > 180 and r < 100, f"blue robot at (-3, -2) m: pixel is {r, g, b}")
        # Field green where nothing is, a white line on the half-way line, the ball at the centre.
        r, g, b = rgb(*point(2.0, -1.0))
        check(g > r + 40 and g > b + 40, f"field green at (2, -1) m: {r, g, b}")
        r, g, b = on_line(*point(0.0, 2.0))
        check(min(r, g, b) > 200, f"the half-way line at (0, 2) m: {r, g, b}")
        r, g, b = rgb(*point(0.0, 0.0))
        check(r > 200 and 60 < g < 180 and b < 80, f"the ball at the centre: {r, g, b}")
        # The field's corners from the geometry: the touch line at (6, 4.5) is white.
        r, g, b = on_line(*point(-3.0, 4.5))
        check(min(r, g, b) > 200, f"the touch line at (-3, 4.5) m: {r, g, b}")
        # A chip in flight: this frame with the ball's height and landing point added, drawn by
        # the page's own drawFrame and camera on a canvas of the page's size. An orange ring
        # round the landing point (2, -1) m, the field green inside it; without the landing
        # point, none there.
        ring = driver.execute_script("""
          const cam = window.rdView.camera, src = cam.canvas;
          const draw = (landing) => {
            const f = JSON.parse(JSON.stringify(window.rdView.state.frame));
            f.snapshot.ball = {pos_m: [0, 0], vel_mps: [3, -1.5], last_seen_s: 0, height_m: 0.42,
                               landing_m: landing, landing_s: landing ? 1 : null};
            const c = document.createElement("canvas"); c.width = src.width; c.height = src.height;
            const ctx = c.getContext("2d"); drawFrame(ctx, cam, f); return ctx;
          };
          const [x, y] = cam.toScreen(2.0, -1.0), r = Math.max(6, 0.06 * cam.scale);
          const box = (ctx, px, py) => Array.from(ctx.getImageData(Math.round(px) - 1, Math.round(py) - 1, 3, 3).data);
          const on = draw([2.0, -1.0]), off = draw(null);
          return {ring: box(on, x + r, y), inside: box(on, x, y), without: box(off, x + r, y)};
        """)
        orange = lambda d: any(d[i] > 200 and 80 < d[i + 1] < 160 and d[i + 2] < 60 for i in range(0, len(d), 4))
        check(orange(ring["ring"]), f"the landing ring at (2, -1) m: {ring['ring']}")
        check(not orange(ring["inside"]), f"inside the landing ring: {ring['inside']}")
        check(not orange(ring["without"]), f"no landing point, no ring: {ring['without']}")
        errors = console_errors(driver)
        check(not errors, f"console errors: {errors}")
        print(f"screenshot {shot}: robot 3 (yellow) at page {point(2.0, 1.0)}, robot 5 (blue) at {point(-3.0, -2.0)}, "
              f"{scale:.1f} px/m")
    finally:
        rd.stop()


def case_settings(args, driver):
    log = make_log(args, os.path.join(args.work, "match.log"), "30")
    rd = Rd([args.rd, "replay", log, "--soccer", "--playbook", args.playbook], args.work, "settings")
    try:
        driver.get(rd.url)
        f = wait_for("a frame with a decision", lambda: (lambda f: f if f and f["decision"] else None)(frame(driver)))
        check(f["status"]["our_color"] == "yellow" and f["status"]["max_robots"] == 8, f"defaults: {f['status']}")
        check(len(f["decision"]["commands"]) == 8, "8 robots commanded at first")
        yellow0 = next(r for r in f["snapshot"]["ours"] if r["id"] == 0)["pos_m"]
        blue0 = next(r for r in f["snapshot"]["theirs"] if r["id"] == 0)["pos_m"]
        check(math.dist(yellow0, blue0) > 1.0, "yellow 0 and blue 0 far apart (the check below means something)")
        # Team colour: the host tracks the blue robots as ours.
        Select(driver.find_element(By.ID, "team_color")).select_by_value("blue")
        f = wait_for("our colour blue", lambda: (lambda f: f if f and f["snapshot"]["our_color"] == "blue" else None)(frame(driver)))
        ours0 = next(r for r in f["snapshot"]["ours"] if r["id"] == 0)["pos_m"]
        # Blue plays on the positive half (the referee says): its team frame is turned by pi.
        check(f["snapshot"]["flipped"], "blue's team frame is the vision frame turned round")
        expected = [-blue0[0], -blue0[1]]
        check(math.dist(ours0, expected) < 0.8, f"our robot 0 is the blue one now: {ours0} vs blue {expected}")
        check(f["status"]["our_color"] == "blue", "the status says blue")
        # Robot count: the engine commands 3 robots.
        Select(driver.find_element(By.ID, "max_robots")).select_by_value("3")
        f = wait_for("3 robots commanded",
                     lambda: (lambda f: f if f and f["decision"] and len(f["decision"]["commands"]) == 3 else None)(frame(driver)))
        check(f["status"]["max_robots"] == 3, "the status says 3")
        # Play lock: the engine plays the play named, forced.
        Select(driver.find_element(By.ID, "play_lock")).select_by_value("defend")
        f = wait_for("the play locked to defend",
                     lambda: (lambda f: f if f and f["decision"]["debug"]["play"] == "defend" else None)(frame(driver)))
        check("forced" in f["decision"]["debug"]["play_reason"], f"reason: {f['decision']['debug']['play_reason']}")
        check(f["status"]["play_lock"] == "defend", "the status says defend")
        # A setting the host refuses comes back with its reason.
        reply = driver.execute_script(
            "return fetch('/api/settings', {method: 'POST', body: '{\"play_lock\": \"no-such-play\"}'})"
            ".then(r => r.json());")
        check(reply.get("ok"), f"well-formed request taken: {reply}")
        wait_for("the refusal shown", lambda: "no play named 'no-such-play'" in driver.find_element(By.ID, "refused").text)
        errors = console_errors(driver)
        check(not errors, f"console errors: {errors}")
    finally:
        rd.stop()


def sequence(driver):
    f = frame(driver)
    return f["snapshot"]["sequence"] if f and f["snapshot"] else None


def case_playback(args, driver):
    log = make_log(args, os.path.join(args.work, "playback.log"), "6")
    rd = Rd([args.rd, "replay", log, "--paused"], args.work, "playback")
    try:
        driver.get(rd.url)
        f = wait_for("the status before any frame", lambda: frame(driver))
        check(f["snapshot"] is None and f["timeline"]["paused"], "held before the first frame (--paused)")
        time.sleep(0.5)
        check(frame(driver)["snapshot"] is None, "still held")
        driver.find_element(By.ID, "step").click()
        wait_for("the first frame", lambda: sequence(driver) == 0)
        driver.find_element(By.ID, "step").click()
        wait_for("one frame on", lambda: sequence(driver) == 1)
        time.sleep(0.5)
        check(sequence(driver) == 1, "still held after the step")
        # Play, pause, step: exactly one frame further.
        driver.find_element(By.ID, "resume").click()
        wait_for("playing", lambda: (sequence(driver) or 0) > 20)
        wait_for("playing", lambda: not frame(driver)["timeline"]["paused"])
        driver.find_element(By.ID, "pause").click()
        wait_for("paused", lambda: frame(driver)["timeline"]["paused"])
        time.sleep(0.3)
        held = sequence(driver)
        time.sleep(0.5)
        check(sequence(driver) == held, f"paused: the frame stays ({held} -> {sequence(driver)})")
        t_before = frame(driver)["timeline"]["t_s"]
        driver.find_element(By.ID, "step").click()
        wait_for("one frame on from the pause", lambda: sequence(driver) == held + 1)
        time.sleep(0.5)
        check(sequence(driver) == held + 1, "exactly one frame")
        dt = frame(driver)["timeline"]["t_s"] - t_before
        check(0.0 <= dt < 0.02, f"one camera frame later: {dt * 1000:.1f} ms")
        # Seek on the timeline, paused: the frame there.
        driver.execute_script("const b = document.getElementById('timeline'); b.value = '4'; b.dispatchEvent(new Event('change'));")
        wait_for("the seek to 4 s", lambda: abs(frame(driver)["timeline"]["t_s"] - 4.0) < 0.05)
        errors = console_errors(driver)
        check(not errors, f"console errors: {errors}")
        print(f"stepped {held} -> {held + 1} ({dt * 1000:.1f} ms of log), sought to {frame(driver)['timeline']['t_s']:.3f} s")
    finally:
        rd.stop()


def case_fps(args, driver):
    log = make_log(args, os.path.join(args.work, "fps.log"), "20")
    rd = Rd([args.rd, "replay", log, "--soccer", "--playbook", args.playbook], args.work, "fps")
    try:
        driver.get(rd.url)
        f = wait_for("a frame with routes",
                     lambda: (lambda f: f if f and f["decision"] and f["decision"]["debug"]["robots"] else None)(frame(driver)))
        time.sleep(1.0)
        s0 = driver.execute_script("const s = window.rdView.state; return [performance.now(), s.draws, s.messages];")
        time.sleep(4.0)
        s1 = driver.execute_script("const s = window.rdView.state; return [performance.now(), s.draws, s.messages, s.drawMs];")
        seconds = (s1[0] - s0[0]) / 1000
        fps = (s1[1] - s0[1]) / seconds
        messages = (s1[2] - s0[2]) / seconds
        f = frame(driver)
        routes = sum(1 for r in f["decision"]["debug"]["robots"] if len(r["route_m"]) > 1)
        robots = len(f["snapshot"]["ours"]) + len(f["snapshot"]["theirs"])
        print(f"page: {fps:.1f} frames drawn per second, {messages:.1f} messages per second, {s1[3]:.2f} ms per draw; "
              f"{robots} robots, {routes} routes drawn")
        check(robots == 22, f"2 x 11 robots: {robots}")
        check(routes >= 1, "routes drawn")
        check(fps > 10, f"page fps {fps:.1f}")
        check(not console_errors(driver), "console errors")
    finally:
        rd.stop()


def case_sim(args, driver):
    """rd sim with the view: the match in the page, a setting from the page reaching our team."""
    rd = Rd([args.rd, "sim", "--duration", "12", "--speed", "1", "--seed", "3", "--quiet", "--playbook", args.playbook],
            args.work, "sim")
    try:
        driver.get(rd.url)
        f = wait_for("a frame of the match", lambda: (lambda f: f if f and f["decision"] else None)(frame(driver)), 30)
        check(f["status"]["source"] == "sim", f"source: {f['status']['source']}")
        check(len(f["snapshot"]["ours"]) == 6 and len(f["snapshot"]["theirs"]) == 6, "6 robots a side seen")
        check(len(f["decision"]["commands"]) == 6, "our 6 robots commanded")
        Select(driver.find_element(By.ID, "play_lock")).select_by_value("defend")
        f = wait_for("the play locked to defend",
                     lambda: (lambda f: f if f and f["decision"]["debug"]["play"] == "defend" else None)(frame(driver)))
        check("forced" in f["decision"]["debug"]["play_reason"], f"reason: {f['decision']['debug']['play_reason']}")
        driver.save_screenshot(os.path.join(args.work, "sim.png"))
        errors = console_errors(driver)
        check(not errors, f"console errors: {errors}")
        # The match ends by itself; rd sim must then exit 0.
        rd.proc.wait(90)
    finally:
        rd.stop()


def case_field(args, driver):
    # The log's geometry has one line and one arc (vision frame = our team frame: yellow
    # defends -x) and no others: the half-way line and the touch lines its sizes would give
    # must not be drawn, the upper half of the arc (a1 0, a2 pi) must, its lower half not.
    line = ((-5.0, -4.0), (-1.0, -1.0))
    arc_c, arc_r = (3.0, -2.0), 1.0
    log = make_log(args, os.path.join(args.work, "field.log"), "6", "--alone", "--place", "yellow,3,2.0,1.0",
                   "--line", "-5,-4,-1,-1", "--arc", f"{arc_c[0]},{arc_c[1]},{arc_r},0,{math.pi}")
    rd = Rd([args.rd, "replay", log], args.work, "field")
    try:
        driver.get(rd.url)
        wait_for("a frame with the log's markings", lambda: (lambda f: f if f and f["snapshot"] and f["snapshot"]["field"]
                                                             ["markings"] and any(r["id"] == 3 for r in f["snapshot"]["ours"])
                                                             else None)(frame(driver)))
        markings = frame(driver)["snapshot"]["field"]["markings"]
        check(len(markings["lines"]) == 1 and len(markings["arcs"]) == 1, f"one line and one arc: {markings}")
        time.sleep(0.5)
        image = screenshot(driver, os.path.join(args.work, "field.png"))
        scale = driver.execute_script("return window.rdView.camera.scale;")
        (x1, y1), (x2, y2) = line
        length = math.hypot(x2 - x1, y2 - y1)
        nx, ny = -(y2 - y1) / length, (x2 - x1) / length  # the line's normal
        for k in range(1, 10):
            t = k / 10
            x, y = x1 + t * (x2 - x1), y1 + t * (y2 - y1)
            p = near_line(image, *page_point(driver, x, y))
            check(is_white(p), f"the log's line at ({x:.2f}, {y:.2f}) m: {p}")
            p = image.getpixel(tuple(round(v) for v in page_point(driver, x + 0.15 * nx, y + 0.15 * ny)))
            check(is_green(p), f"0.15 m beside the line: {p}")
        for deg in (10, 45, 90, 135, 170):
            a = math.radians(deg)
            p = near_line(image, *page_point(driver, arc_c[0] + arc_r * math.cos(a), arc_c[1] + arc_r * math.sin(a)))
            check(is_white(p), f"the arc at {deg} degrees: {p}")
        for deg in (-30, -90, -150):
            a = math.radians(deg)
            p = near_line(image, *page_point(driver, arc_c[0] + arc_r * math.cos(a), arc_c[1] + arc_r * math.sin(a)))
            check(is_green(p), f"no arc at {deg} degrees (a1 0 to a2 pi only): {p}")
        for what, x, y in (("half-way line", 0.0, 2.0), ("touch line", -3.0, 4.5), ("centre circle", 0.0, -0.5)):
            p = near_line(image, *page_point(driver, x, y))
            check(is_green(p), f"no {what} at ({x}, {y}) m (the log sent lines, not that one): {p}")

        # The robot on the screenshot, before and after zoom, pan and flip: once the replay has
        # ended (no new snapshot for 0.5 s), so the robot stands still between the screenshots
        # (under tsan the log was still playing and it moved 2 px).
        def replay_ended():
            before_seq = frame(driver)["snapshot"]["sequence"]
            time.sleep(0.5)
            return frame(driver)["snapshot"]["sequence"] == before_seq

        wait_for("the replay's end", replay_ended, timeout_s=60.0)
        canvas = driver.find_element(By.ID, "field")
        rect = driver.execute_script("const r = arguments[0].getBoundingClientRect(); "
                                     "return [r.left, r.top, r.width, r.height];", canvas)
        centre = (rect[0] + rect[2] / 2, rect[1] + rect[3] / 2)

        def robot_on(image, expected):
            c = blob_centre(image, expected, int(0.2 * driver.execute_script("return window.rdView.camera.scale;")) + 6,
                            is_yellow)
            check(c is not None, f"a yellow robot near page {expected}")
            return c

        before = robot_on(image, page_point(driver, 2.0, 1.0))
        # Zoom: a wheel of -400 px round the field's point (1, 0) m: the zoom goes to e^0.4 and
        # that point stays; the robot's distance from it grows by e^0.4.
        fixed = tuple(round(v) for v in page_point(driver, 1.0, 0.0))  # the wheel's point is a whole pixel
        ActionChains(driver).scroll_from_origin(ScrollOrigin.from_viewport(*fixed), 0, -400).perform()
        wait_for("the zoom", lambda: driver.execute_script("return window.rdView.camera.zoom;") > 1.01)
        time.sleep(0.3)
        zoom = driver.execute_script("return window.rdView.camera.zoom;")
        check(abs(zoom - math.exp(0.4)) < 0.01, f"zoom {zoom:.4f}, expected e^0.4 = {math.exp(0.4):.4f}")
        image = screenshot(driver, os.path.join(args.work, "field-zoomed.png"))
        expected = (fixed[0] + (before[0] - fixed[0]) * zoom, fixed[1] + (before[1] - fixed[1]) * zoom)
        zoomed = robot_on(image, expected)
        check(math.dist(zoomed, expected) < 3, f"zoomed: the robot at {zoomed}, expected {expected}")
        check(math.dist(zoomed, before) > 40, f"the zoom moved the robot ({before} -> {zoomed})")
        # Pan: a drag of (+120, -80) px on an empty part of the field moves it as much.
        start = page_point(driver, -2.0, 2.0)
        drag(driver, start, (start[0] + 120, start[1] - 80))
        time.sleep(0.3)
        image = screenshot(driver, os.path.join(args.work, "field-panned.png"))
        expected = (zoomed[0] + 120, zoomed[1] - 80)
        panned = robot_on(image, expected)
        check(math.dist(panned, expected) < 2, f"panned: the robot at {panned}, expected {expected}")
        # Flip (zoom and pan reset): the robot mirrored through the canvas's centre.
        driver.find_element(By.ID, "reset_view").click()
        driver.find_element(By.ID, "flip").click()
        time.sleep(0.3)
        image = screenshot(driver, os.path.join(args.work, "field-flipped.png"))
        expected = (2 * centre[0] - before[0], 2 * centre[1] - before[1])
        flipped = robot_on(image, expected)
        check(math.dist(flipped, expected) < 2, f"flipped: the robot at {flipped}, expected {expected}")
        check(is_green(image.getpixel(tuple(round(v) for v in before))), "nothing left where it was")
        p = near_line(image, *page_point(driver, x1 + 0.5 * (x2 - x1), y1 + 0.5 * (y2 - y1)))
        check(is_white(p), f"the line flipped with it: {p}")
        errors = console_errors(driver)
        check(not errors, f"console errors: {errors}")
        print(f"field: {scale:.1f} px/m; robot at page {before}; zoom e^0.4 round {fixed} -> {zoomed}; "
              f"pan (+120, -80) -> {panned}; flip -> {flipped}")
    finally:
        rd.stop()


def sim_time(driver):
    f = frame(driver)
    return f["timeline"]["t_s"] if f and f["timeline"] and f["snapshot"] else None


def rate(rd, seconds):
    """Simulated seconds per wall second over `seconds`, from the host's newest frames."""
    t0, s0 = time.monotonic(), host_frame(rd)["timeline"]["t_s"]
    time.sleep(seconds)
    t1, s1 = time.monotonic(), host_frame(rd)["timeline"]["t_s"]
    return (s1 - s0) / (t1 - t0)


def drag(driver, frm, to):
    """Mouse down at page point frm, moved in steps, let go at page point to."""
    actions = ActionChains(driver, duration=20)
    actions.w3c_actions.pointer_action.move_to_location(round(frm[0]), round(frm[1]))
    actions.w3c_actions.pointer_action.pointer_down()
    for k in range(1, 6):
        actions.w3c_actions.pointer_action.move_to_location(round(frm[0] + (to[0] - frm[0]) * k / 5),
                                                            round(frm[1] + (to[1] - frm[1]) * k / 5))
    actions.w3c_actions.pointer_action.pointer_up()
    actions.perform()


def case_sim_controls(args, driver):
    # One camera over the whole field: each vision frame is one packet, one snapshot, and its
    # raw detections are everything the vision saw then. The scripted opponent costs little,
    # so that as fast as possible is well above real time on a busy machine too. A long match:
    # as fast as possible runs some 100 simulated seconds in the seconds it is measured.
    rd = Rd([args.rd, "sim", "--duration", "1200", "--speed", "1", "--seed", "3", "--quiet", "--playbook", args.playbook,
             "--camera-columns", "1", "--camera-rows", "1", "--opponent", "scripted"], args.work, "sim-controls")
    try:
        driver.get(rd.url)
        f = wait_for("a frame of the match", lambda: (lambda f: f if f and f["decision"] else None)(frame(driver)), 30)
        check(f["status"]["speed"] == 1 and f["timeline"] and not f["timeline"]["paused"], f"running at 1x: {f['status']}")
        check(driver.find_element(By.ID, "playback_title").text == "Simulator", "the simulator's controls shown")
        check(not driver.find_element(By.ID, "timeline").is_displayed(), "no seeking in a simulation")
        # Speed: the rate simulated time goes at, measured on the page's frames.
        speed = Select(driver.find_element(By.ID, "speed"))
        rates = {}
        for value in ("1", "0.25", "0"):
            speed.select_by_value(value)
            wait_for(f"speed {value}", lambda: frame(driver)["status"]["speed"] == float(value))
            time.sleep(0.5)
            rates[value] = rate(rd, 3.0)
        print("simulated seconds per wall second: " + ", ".join(f"{k}x {v:.3f}" for k, v in rates.items()))
        check(0.2 < rates["0.25"] < 0.3, f"at 0.25x: {rates['0.25']:.3f}")
        check(rates["1"] > 2.5 * rates["0.25"], f"1x ({rates['1']:.3f}) against 0.25x ({rates['0.25']:.3f})")
        check(rates["1"] < 1.1, f"1x is not faster than real time: {rates['1']:.3f}")
        # As fast as possible is as fast as this machine goes, which on a busy one may be no
        # faster than real time: no slower than 1x, and well above the 0.25x pace.
        check(rates["0"] > 0.9 * rates["1"] and rates["0"] > 2.5 * rates["0.25"],
              f"as fast as possible ({rates['0']:.3f}) against 1x ({rates['1']:.3f}) and 0.25x")
        speed.select_by_value("1")
        # Pause: simulated time stops, on the page and on the host's own stream.
        driver.find_element(By.ID, "pause").click()
        wait_for("paused", lambda: frame(driver)["timeline"]["paused"])
        time.sleep(0.3)
        held, held_host = frame(driver), host_frame(rd)
        time.sleep(1.0)
        later, later_host = frame(driver), host_frame(rd)
        check(later["snapshot"]["sequence"] == held["snapshot"]["sequence"], "paused: the page's frame stays")
        check(later_host["snapshot"]["t_capture_s"] == held_host["snapshot"]["t_capture_s"] and
              later_host["timeline"]["t_s"] == held_host["timeline"]["t_s"], "paused: the host's newest frame stays")
        check(later_host["timeline"]["t_s"] == held["timeline"]["t_s"], "the page shows the host's newest frame")
        # Step: one vision frame (60 Hz: 16 or 17 ms of simulated time), then held again.
        steps = []
        for _ in range(3):
            before = host_frame(rd)
            driver.find_element(By.ID, "step").click()
            wait_for("a step", lambda: host_frame(rd)["snapshot"]["sequence"] != before["snapshot"]["sequence"])
            time.sleep(0.5)
            after = host_frame(rd)
            check(frame(driver)["snapshot"]["sequence"] == after["snapshot"]["sequence"], "the page has the step")
            dt = after["timeline"]["t_s"] - before["timeline"]["t_s"]
            dcapture = after["snapshot"]["t_capture_s"] - before["snapshot"]["t_capture_s"]
            check(after["snapshot"]["sequence"] == before["snapshot"]["sequence"] + 1, "one snapshot on")
            check(0.0155 < dt < 0.0175 and 0.0155 < dcapture < 0.0175,
                  f"one frame on: {dt * 1000:.2f} ms received, {dcapture * 1000:.2f} ms captured")
            check(after["timeline"]["paused"], "still paused")
            steps.append((after["snapshot"]["sequence"] - before["snapshot"]["sequence"], dt))
        print("steps (snapshots, simulated ms): " + "; ".join(f"{n}, {dt * 1000:.1f}" for n, dt in steps))
        # The ball dragged to a spot clear of the robots (a robot there would push it in the
        # placement's frame): the next vision frame sees it there.
        f = frame(driver)
        ball = f["snapshot"]["ball"]["pos_m"]
        robots = [r["pos_m"] for r in f["snapshot"]["ours"] + f["snapshot"]["theirs"]]
        spots = [(1.0, -1.5), (-1.0, -1.5), (1.0, 1.5), (-1.0, 1.5), (2.0, 0.0), (-2.0, 0.0), (0.0, 2.0), (0.0, -2.0)]
        target = max(spots, key=lambda p: min([math.dist(p, r) for r in robots] + [math.dist(p, ball) - 0.4]))
        drag(driver, page_point(driver, *ball), page_point(driver, *target))
        f = wait_for("the ball seen where it was put", lambda: (lambda f: f if f["snapshot"]["detections"]["balls"] and min(
            math.dist(b["pos_m"], target) for b in f["snapshot"]["detections"]["balls"]) < 0.5 else None)(frame(driver)))
        seen = min((b["pos_m"] for b in f["snapshot"]["detections"]["balls"]), key=lambda p: math.dist(p, target))
        check(math.dist(seen, target) < 0.03, f"the vision sees the ball at {seen}, put at {target}")
        check(f["timeline"]["paused"], "still paused after the placement's frame")
        # The tracker takes it some frames later, stepped: a jump is not the ball until a ball at
        # 10 m/s could have gone that far unseen. A ball the tracker believed in a chip's flight
        # when the match was paused is believed until its predicted landing, and the reach counts
        # from there (a 6 m jump after a landing: 0.6 s more), so up to 2 s (120 frames).
        for tracker_frames in range(120):
            if f["snapshot"]["ball"] and math.dist(f["snapshot"]["ball"]["pos_m"], target) < 0.03:
                break
            seq = f["snapshot"]["sequence"]
            driver.find_element(By.ID, "step").click()
            f = wait_for("a step", lambda: (lambda g: g if g["snapshot"]["sequence"] != seq else None)(frame(driver)))
        tracked_ball = f["snapshot"]["ball"]["pos_m"]
        check(math.dist(tracked_ball, target) < 0.03, f"the tracked ball at {tracked_ball}, put at {target}: "
              f"{f['snapshot']['ball']}, seen {f['snapshot']['detections']['balls']}, robots {robots}")
        # One of our robots, clear of the ball, dragged to (-1, 1) m.
        robot = next(r for r in f["snapshot"]["ours"] if math.dist(r["pos_m"], tracked_ball) > 0.3)
        others = [r["pos_m"] for r in f["snapshot"]["ours"] + f["snapshot"]["theirs"] if r["id"] != robot["id"] or
                  r not in f["snapshot"]["ours"]]
        target_robot = max([(-1.0, 1.0), (1.0, 1.0), (-1.0, -1.0), (1.0, -1.0), (-2.0, 1.0), (2.0, -1.0)],
                           key=lambda p: min([math.dist(p, r) for r in others] + [math.dist(p, tracked_ball)]))
        drag(driver, page_point(driver, *robot["pos_m"]), page_point(driver, *target_robot))
        f = wait_for(f"robot {robot['id']} seen where it was put", lambda: (lambda f: f if any(
            r["id"] == robot["id"] and math.dist(r["pos_m"], target_robot) < 0.3 for r in f["snapshot"]["detections"]["ours"])
            else None)(frame(driver)))
        seen_robot = next(r["pos_m"] for r in f["snapshot"]["detections"]["ours"] if r["id"] == robot["id"] and
                          math.dist(r["pos_m"], target_robot) < 0.3)
        check(math.dist(seen_robot, target_robot) < 0.05, f"the vision sees robot {robot['id']} at {seen_robot}")
        time.sleep(0.5)
        shot = os.path.join(args.work, "sim-controls.png")
        driver.save_screenshot(shot)
        # Played on: simulated time goes again.
        t_paused = frame(driver)["timeline"]["t_s"]
        driver.find_element(By.ID, "resume").click()
        wait_for("playing again", lambda: sim_time(driver) > t_paused + 0.5)
        errors = console_errors(driver)
        check(not errors, f"console errors: {errors}")
        print(f"ball put at {target}: vision {seen[0]:.3f}, {seen[1]:.3f} in the placement's frame, tracker "
              f"{tracked_ball[0]:.3f}, {tracked_ball[1]:.3f} {tracker_frames} frames later; robot {robot['id']} from "
              f"{robot['pos_m'][0]:.2f}, {robot['pos_m'][1]:.2f} put at {target_robot}: vision {seen_robot[0]:.3f}, "
              f"{seen_robot[1]:.3f}; screenshot {shot}")
    finally:
        rd.stop()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("case", choices=["page", "settings", "playback", "fps", "field", "sim", "sim-controls"])
    p.add_argument("--rd", required=True)
    p.add_argument("--make-log", required=True)
    p.add_argument("--playbook", required=True)
    p.add_argument("--work", required=True)
    args = p.parse_args()
    args.work = os.path.join(args.work, args.case)
    os.makedirs(args.work, exist_ok=True)
    driver = browser(args.work)
    try:
        globals()[f"case_{args.case.replace('-', '_')}"](args, driver)
    except Failure as e:
        print(f"FAIL: {e}", file=sys.stderr)
        for rd in STARTED:
            print(f"rd exited {rd.proc.returncode}; its stderr ends:\n{open(rd.err_path).read()[-2000:]}", file=sys.stderr)
        return 1
    finally:
        driver.quit()
    for rd in STARTED:
        if rd.proc.returncode != 0:
            print(f"FAIL: rd exited {rd.proc.returncode}:\n{open(rd.err_path).read()[-4000:]}", file=sys.stderr)
            return 1
    print(f"{args.case}: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
