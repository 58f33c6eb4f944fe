#!/usr/bin/python3
"""The web view in a real headless browser (Debian's chromium and its driver, through
Selenium), against `rd replay --view` on synthetic logs from make_match_log.

  view_browser_test.py CASE --rd RD --make-log MAKE_LOG --playbook DIR --work DIR

CASE:
  page      the page loads from rd with no console errors; the screenshot's pixels show
            the field and a robot where the log put one (saved as WORK/view.png)
  settings  team colour, robot count and play lock changed in the page reach the host and
            change what it does (whose robots it tracks as ours, how many it commands,
            which play it plays)
  playback  a replay paused and stepped from the page advances one frame; a seek moves it
  fps       frames per second the page keeps with 2 x 11 robots and routes drawn (printed)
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

from PIL import Image
from selenium import webdriver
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


def main():
    p = argparse.ArgumentParser()
    p.add_argument("case", choices=["page", "settings", "playback", "fps", "sim"])
    p.add_argument("--rd", required=True)
    p.add_argument("--make-log", required=True)
    p.add_argument("--playbook", required=True)
    p.add_argument("--work", required=True)
    args = p.parse_args()
    args.work = os.path.join(args.work, args.case)
    os.makedirs(args.work, exist_ok=True)
    driver = browser(args.work)
    try:
        globals()[f"case_{args.case}"](args, driver)
    except Failure as e:
        print(f"FAIL: {e}", file=sys.stderr)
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
