#!/usr/bin/env python3
"""Opens a sylva report in headless Chromium and checks it as a person would see it (docs/report.md).

Starts its own Chromium (a fresh profile in a temporary folder, no network but the DevTools port on
127.0.0.1), drives it through the DevTools protocol with the small WebSocket client below (Python's
standard library only), and stops it. Fails when the page logs a console error or an uncaught exception,
asks for anything that is not in the file, draws no charts, leaves an expected section out, or (with
--expect-scene) leaves the 3D view's canvas blank. Keeps a screenshot of the whole page.

With --expect-chart ID=CURVES,POINTS the chart in the element #ID must have that many curves (lines) and
points; with --switch SELECT_ID the page's <select> #SELECT_ID is set to its next choice, and the chart beside
it (in the same .sweep-chart) must change, keep the counts of its --expect-chart, and log no error.

Usage: browser_test.py REPORT.html --screenshot OUT.png [--expect-sections a,b] [--forbid-sections c,d]
                       [--expect-scene] [--expect-chart ID=CURVES,POINTS ...] [--switch SELECT_ID ...]
                       [--clip SELECTOR --clip-screenshot OUT.png] [--chromium PATH] [--timeout S]
"""

import argparse
import base64
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

# Headless as root, nothing started in the background, WebGL through SwiftShader (no GPU needed).
CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-default-apps", "--disable-extensions", "--mute-audio", "--hide-scrollbars",
    "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
    "--remote-debugging-address=127.0.0.1", "--remote-debugging-port=0",
]


class WebSocket:
    """A client for one WebSocket (RFC 6455): text frames out (masked), text or binary frames in."""

    def __init__(self, url, timeout):
        assert url.startswith("ws://"), url
        host_port, _, path = url[5:].partition("/")
        host, _, port = host_port.partition(":")
        self.sock = socket.create_connection((host, int(port)), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        request = (f"GET /{path} HTTP/1.1\r\nHost: {host_port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                   f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n")
        self.sock.sendall(request.encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise RuntimeError("the DevTools socket closed during the handshake")
            head += chunk
        status, _, rest = head.partition(b"\r\n\r\n")
        if b" 101 " not in status.split(b"\r\n")[0]:
            raise RuntimeError(f"WebSocket handshake refused: {status.decode(errors='replace')}")
        self.buffer = rest

    def _read(self, n):
        while len(self.buffer) < n:
            chunk = self.sock.recv(max(65536, n - len(self.buffer)))
            if not chunk:
                raise RuntimeError("the DevTools socket closed")
            self.buffer += chunk
        out, self.buffer = self.buffer[:n], self.buffer[n:]
        return out

    def send(self, text, opcode=1):
        payload = text.encode() if isinstance(text, str) else text
        n = len(payload)
        header = bytes([0x80 | opcode])
        if n < 126:
            header += bytes([0x80 | n])
        elif n < 65536:
            header += bytes([0x80 | 126]) + n.to_bytes(2, "big")
        else:
            header += bytes([0x80 | 127]) + n.to_bytes(8, "big")
        mask = os.urandom(4)
        masked = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
        self.sock.sendall(header + mask + masked)

    def receive(self):
        message = b""
        while True:
            b0, b1 = self._read(2)
            opcode, n = b0 & 0x0F, b1 & 0x7F
            if n == 126:
                n = int.from_bytes(self._read(2), "big")
            elif n == 127:
                n = int.from_bytes(self._read(8), "big")
            mask = self._read(4) if b1 & 0x80 else None
            payload = self._read(n)
            if mask:
                payload = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
            if opcode == 8:
                raise RuntimeError("the browser closed the DevTools socket")
            if opcode == 9:
                self.send(payload, opcode=10)
                continue
            if opcode in (0, 1, 2):
                message += payload
                if b0 & 0x80:
                    return message.decode()

    def close(self):
        try:
            self.sock.close()
        except OSError:
            pass


class DevTools:
    """Commands to one page, with every event kept for the checks."""

    def __init__(self, ws):
        self.ws, self.next_id, self.events = ws, 0, []

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.receive())
            if msg.get("id") == self.next_id:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg.get("result", {})
            if "method" in msg:
                self.events.append(msg)

    def wait_for(self, method, deadline):
        while time.time() < deadline:
            if any(e["method"] == method for e in self.events):
                return True
            self.call("Runtime.evaluate", expression="1")  # lets events arrive
            time.sleep(0.1)
        return False

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise RuntimeError(f"evaluating the check failed: {r['exceptionDetails']}")
        return r["result"].get("value")


def start_chromium(binary, profile, log):
    proc = subprocess.Popen([binary, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", "about:blank"],
                            stdout=log, stderr=log, stdin=subprocess.DEVNULL)
    port_file = os.path.join(profile, "DevToolsActivePort")
    deadline = time.time() + 30
    while time.time() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"chromium exited with code {proc.returncode} before it listened")
        if os.path.exists(port_file):
            lines = open(port_file).read().split()
            if lines:
                return proc, int(lines[0])
        time.sleep(0.1)
    raise RuntimeError("chromium did not open its DevTools port within 30 s")


def page_socket(port, timeout):
    deadline = time.time() + 10
    while True:
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=timeout) as r:
            pages = [t for t in json.load(r) if t.get("type") == "page"]
        if pages or time.time() > deadline:
            break
        time.sleep(0.1)
    if not pages:
        raise RuntimeError("chromium has no page to drive")
    return WebSocket(pages[0]["webSocketDebuggerUrl"], timeout)


# Read back in the page: the report's own status, each chart's marks, and the 3D canvas's pixels
# (drawn into a 2D canvas; the renderer keeps its drawing buffer).
CHECK_JS = r"""
(() => {
  const s = window.sylva_report || {};
  const charts = Array.from(document.querySelectorAll('svg.chart, svg.polar')).map((g) =>
    g.querySelectorAll('path.series, circle.point, path.cell, rect[fill]').length);
  let canvas = null;
  const c = document.querySelector('#scene canvas');
  if (c) {
    const w = c.width, h = c.height, t = document.createElement('canvas');
    t.width = w; t.height = h;
    const g = t.getContext('2d');
    g.drawImage(c, 0, 0);
    const px = g.getImageData(0, 0, w, h).data, bg = [px[0], px[1], px[2]];
    let differ = 0;
    const colours = new Set();
    for (let i = 0; i < px.length; i += 4) {
      if (Math.abs(px[i] - bg[0]) + Math.abs(px[i + 1] - bg[1]) + Math.abs(px[i + 2] - bg[2]) > 12) ++differ;
      if (i % 64 === 0) colours.add((px[i] >> 3) << 10 | (px[i + 1] >> 3) << 5 | (px[i + 2] >> 3));
    }
    canvas = {width: w, height: h, drawn: differ / (w * h), colours: colours.size};
  }
  // Hovering a chart's point shows its value in the page's tooltip.
  let hover = null;
  const point = document.querySelector('circle.point, path.cell');
  if (point) {
    const r = point.getBoundingClientRect();
    point.dispatchEvent(new MouseEvent('mousemove', {bubbles: true, clientX: r.left + 1, clientY: r.top + 1}));
    const t = document.querySelector('.tip');
    hover = t && t.style.display === 'block' ? t.textContent : null;
    point.dispatchEvent(new MouseEvent('mouseleave'));
  }
  return {ready: !!s.ready, errors: s.errors || [], sections: s.sections || [], scene: s.scene, hover: hover,
          triangles: s.scene_triangles || 0, charts: charts, canvas: canvas,
          height: document.documentElement.scrollHeight};
})()
"""


def problems_in(events):
    """Console errors, uncaught exceptions and requests for anything not in the file."""
    out = []
    for e in events:
        m, p = e["method"], e.get("params", {})
        if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            out.append("console." + p["type"] + ": " + " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", [])))
        elif m == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            out.append("uncaught: " + str(d.get("exception", {}).get("description", d.get("text"))))
        elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            out.append("log: " + p["entry"].get("text", ""))
        elif m == "Network.requestWillBeSent":
            url = p.get("request", {}).get("url", "")
            if not url.startswith(("file:", "data:", "about:")):
                out.append("request for " + url)
    return out


def warnings_in(events):
    return [" ".join(str(a.get("value", "")) for a in e["params"].get("args", []))
            for e in events if e["method"] == "Runtime.consoleAPICalled" and e["params"].get("type") == "warning"]


def screenshot(tools, path, clip=None):
    params = {"format": "png", "captureBeyondViewport": True}
    if clip:
        params["clip"] = dict(clip, scale=1)
    data = tools.call("Page.captureScreenshot", **params)["data"]
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "wb") as f:
        f.write(base64.b64decode(data))


# A pixel inside a drawn patch of the 3D canvas, the nearest its middle, in page coordinates (after scrolling
# it into view).
DRAWN_PIXEL_JS = r"""
(() => {
  const c = document.querySelector('#scene canvas');
  c.scrollIntoView({block: 'center'});
  const r = c.getBoundingClientRect(), t = document.createElement('canvas');
  t.width = c.width; t.height = c.height;
  const g = t.getContext('2d');
  g.drawImage(c, 0, 0);
  const px = g.getImageData(0, 0, c.width, c.height).data, bg = [px[0], px[1], px[2]];
  const differ = (i, rgb) => Math.abs(px[i] - rgb[0]) + Math.abs(px[i + 1] - rgb[1]) + Math.abs(px[i + 2] - rgb[2]);
  // Inside one patch, not on a line, an edge or a thin branch: the patches are drawn flat (one colour each),
  // so the pixel differs from the background and the 5 x 5 pixels around it share its colour.
  const inside = (x, y) => {
    const i = 4 * (y * c.width + x), rgb = [px[i], px[i + 1], px[i + 2]];
    if (differ(i, bg) < 40) return false;
    for (let dy = -2; dy <= 2; ++dy)
      for (let dx = -2; dx <= 2; ++dx)
        if (differ(4 * ((y + dy) * c.width + x + dx), rgb) > 6) return false;
    return true;
  };
  let best = null, best_d = Infinity;
  for (let y = 4; y < c.height - 4; y += 3) for (let x = 4; x < c.width - 4; x += 3) {
    if (!inside(x, y)) continue;
    const d = Math.hypot(x - c.width / 2, y - c.height / 2);
    if (d < best_d) { best_d = d; best = [x, y]; }
  }
  if (!best) return null;
  return {x: r.left + best[0] * r.width / c.width, y: r.top + best[1] * r.height / c.height};
})()
"""


def click_scene(tools):
    """A click on a drawn pixel of the 3D view shows that patch's values in the view's readout."""
    at = tools.evaluate(DRAWN_PIXEL_JS)
    if not at:
        return ["the 3D canvas has no drawn pixel to click"]
    for kind in ("mousePressed", "mouseReleased"):
        tools.call("Input.dispatchMouseEvent", type=kind, x=at["x"], y=at["y"], button="left", clickCount=1)
    time.sleep(0.2)
    text = tools.evaluate("document.querySelector('#scene .readout').textContent")
    print(f"browser_test: a click in the 3D view reads: {text[:200]}")
    return [] if text.startswith("patch ") else ["a click on a drawn patch of the 3D view did not show its values"]


# The curves and points of the chart in #ID, and its markup (to see it change).
CHART_JS = r"""
((id) => {
  const box = document.getElementById(id), g = box && box.querySelector('svg.chart');
  if (!g) return null;
  return {curves: g.querySelectorAll('path.series').length, points: g.querySelectorAll('circle.point').length,
          markup: g.outerHTML};
})
"""

# Sets the select #ID to its next choice as a person would (a change event); returns its chart's id and the
# choices before and after.
SWITCH_JS = r"""
((id) => {
  const s = document.getElementById(id);
  if (!s) return null;
  const box = s.closest('.sweep-chart'), before = s.options[s.selectedIndex].text;
  s.selectedIndex = (s.selectedIndex + 1) % s.options.length;
  s.dispatchEvent(new Event('change', {bubbles: true}));
  return {chart: box ? box.id : null, before: before, after: s.options[s.selectedIndex].text};
})
"""


def chart_of(tools, chart_id):
    return tools.evaluate(f"{CHART_JS}({json.dumps(chart_id)})")


def check_charts(tools, args):
    """The charts named by --expect-chart have their curves and points, and each --switch redraws its chart."""
    expected, failures = {}, []
    for spec in args.expect_chart:
        chart_id, _, counts = spec.partition("=")
        curves, _, points = counts.partition(",")
        expected[chart_id] = (int(curves), int(points))
    def counts_fail(chart_id, c, when):
        want = expected.get(chart_id)
        if c is None:
            return [f"no chart in #{chart_id} {when}"]
        if want and (c["curves"], c["points"]) != want:
            return [f"chart #{chart_id} {when} has {c['curves']} curves and {c['points']} points, expected {want[0]} and {want[1]}"]
        return []
    for chart_id in expected:
        c = chart_of(tools, chart_id)
        failures += counts_fail(chart_id, c, "as drawn")
        if c:
            print(f"browser_test: chart #{chart_id}: {c['curves']} curves, {c['points']} points")
    for select_id in args.switch:
        errors_before = len(problems_in(tools.events))
        box = tools.evaluate(f"(() => {{ const s = document.getElementById({json.dumps(select_id)}); "
                             "const b = s && s.closest('.sweep-chart'); return b ? b.id : null; })()")
        if not box:
            failures.append(f"no <select> #{select_id} beside a chart")
            continue
        before = chart_of(tools, box)
        switched = tools.evaluate(f"{SWITCH_JS}({json.dumps(select_id)})")
        time.sleep(0.1)
        after = chart_of(tools, box)
        failures += counts_fail(box, after, f"after #{select_id} changed")
        if before and after and before["markup"] == after["markup"]:
            failures.append(f"chart #{box} did not change when #{select_id} went from '{switched['before']}' to '{switched['after']}'")
        elif after:
            print(f"browser_test: #{select_id} '{switched['before']}' -> '{switched['after']}': chart #{box} redrawn, "
                  f"{after['curves']} curves, {after['points']} points")
        if len(problems_in(tools.events)) > errors_before:
            failures.append(f"changing #{select_id} logged an error")
    return failures


def check_report(tools, args, url):
    deadline = time.time() + args.timeout
    for domain in ("Runtime", "Log", "Network", "Page"):
        tools.call(domain + ".enable")
    tools.call("Emulation.setDeviceMetricsOverride", width=args.width, height=900, deviceScaleFactor=1, mobile=False)
    tools.call("Page.navigate", url=url)
    if not tools.wait_for("Page.loadEventFired", deadline):
        return [f"the page did not load within {args.timeout} s"], None
    result = None
    while time.time() < deadline:
        result = tools.evaluate(CHECK_JS)
        if result["ready"]:
            break
        time.sleep(0.2)
    time.sleep(0.3)  # a last frame of the 3D view, and late console messages
    result = tools.evaluate(CHECK_JS)
    failures = problems_in(tools.events)
    if not result["ready"]:
        failures.append(f"the report's script did not finish within {args.timeout} s")
    failures += ["the report's script: " + e for e in result["errors"]]
    if not result["charts"]:
        failures.append("no chart was drawn")
    elif not result["hover"]:
        failures.append("hovering a chart's point shows no value")
    failures += [f"chart {i} has no marks" for i, n in enumerate(result["charts"]) if n == 0]
    for s in filter(None, args.expect_sections.split(",")):
        if s not in result["sections"]:
            failures.append(f"section '{s}' is missing (the page has {', '.join(result['sections'])})")
    for s in filter(None, args.forbid_sections.split(",")):
        if s in result["sections"]:
            failures.append(f"section '{s}' should not be there (the page has {', '.join(result['sections'])})")
    failures += check_charts(tools, args)
    if args.expect_scene:
        c = result["canvas"]
        if result["scene"] != "drawn" or not c:
            failures.append(f"the 3D view was not drawn (status '{result['scene']}')")
        elif c["drawn"] < 0.01 or c["colours"] < 4:
            failures.append(f"the 3D canvas is blank: {100 * c['drawn']:.2f} % of its pixels drawn, {c['colours']} colours")
        else:
            failures += click_scene(tools)
    tools.call("Emulation.setDeviceMetricsOverride", width=args.width, height=min(int(result["height"]), 16000),
               deviceScaleFactor=1, mobile=False)
    time.sleep(0.3)
    screenshot(tools, args.screenshot)
    if args.clip:
        box = tools.evaluate(f"(() => {{ const r = document.querySelector({json.dumps(args.clip)}).getBoundingClientRect();"
                             " return {x: r.left + scrollX, y: r.top + scrollY, width: r.width, height: r.height}; })()")
        screenshot(tools, args.clip_screenshot, box)
    return failures, result


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("report")
    ap.add_argument("--screenshot", required=True, help="PNG of the whole page, kept as the test's artefact")
    ap.add_argument("--expect-sections", default="", help="comma-separated section ids the page must have")
    ap.add_argument("--forbid-sections", default="", help="comma-separated section ids the page must not have")
    ap.add_argument("--expect-scene", action="store_true", help="the 3D view must be drawn, not blank")
    ap.add_argument("--expect-chart", action="append", default=[], metavar="ID=CURVES,POINTS",
                    help="the chart in #ID has that many curves and points")
    ap.add_argument("--switch", action="append", default=[], metavar="SELECT_ID",
                    help="set the <select> #SELECT_ID to its next choice: its chart must change")
    ap.add_argument("--clip", help="CSS selector of an element to screenshot on its own")
    ap.add_argument("--clip-screenshot", help="where that screenshot goes")
    ap.add_argument("--chromium", default="/usr/bin/chromium")
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--timeout", type=float, default=40)
    args = ap.parse_args()
    if not (shutil.which(args.chromium) or os.access(args.chromium, os.X_OK)):
        print(f"browser_test: chromium not found at {args.chromium} (Debian package chromium; scripts/setup installs it)")
        return 1
    if not os.path.isfile(args.report):
        print(f"browser_test: no report at {args.report}")
        return 1
    url = "file://" + os.path.abspath(args.report)
    profile = tempfile.mkdtemp(prefix="sylva_browser_")
    log_path = os.path.join(profile, "chromium.log")
    proc, ws, started = None, None, time.time()
    try:
        with open(log_path, "wb") as log:
            proc, port = start_chromium(args.chromium, profile, log)
            ws = page_socket(port, args.timeout)
            tools = DevTools(ws)
            failures, result = check_report(tools, args, url)
            for w in warnings_in(tools.events):
                print("browser_test: console warning: " + w)
    except Exception as e:  # the browser itself failed: show its log
        failures, result = [f"{type(e).__name__}: {e}"], None
        try:
            sys.stdout.write(open(log_path, errors="replace").read()[-4000:])
        except OSError:
            pass
    finally:
        if ws:
            ws.close()
        if proc:
            proc.terminate()
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        shutil.rmtree(profile, ignore_errors=True)
    if result:
        c = result["canvas"]
        scene = (f"3D view {result['scene']}, {result['triangles']} triangles, {100 * c['drawn']:.1f} % of the canvas drawn "
                 f"in {c['colours']} colours" if c else f"3D view {result['scene']}")
        print(f"browser_test: {os.path.basename(args.report)}: sections {', '.join(result['sections'])}; "
              f"{len(result['charts'])} charts; {scene}; screenshot {args.screenshot}; {time.time() - started:.1f} s")
    for f in failures:
        print("browser_test: FAIL: " + f)
    if result and result["hover"]:
        print(f"browser_test: hovering a chart's point shows: {result['hover']}")
    print(f"{0 if failures else 1} passed, {1 if failures else 0} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
