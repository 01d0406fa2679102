"""`sixdof analyze --html` in a real browser: headless Chromium, driven over the DevTools
protocol on a pipe (no network port), opens each page and fails on

- any console message of level warning or error, any uncaught exception, any browser
  log entry of level warning or error (a resource that did not load, a blocked request);
- a page missing one of the report's sections, or with an empty or unrendered plot;
- a blank screenshot (one colour, or almost no ink).

Usage: python check_html.py SIXDOF_BINARY [SCREENSHOT_DIR]
"""

import base64
import fcntl
import io
import json
import os
import select
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from PIL import Image

ROOT = Path(__file__).resolve().parent.parent
SECTIONS = [
    "trim",
    "derivatives",
    "models",
    "modes",
    "approximations",
    "handling",
    "roots",
    "responses",
    "notes",
]
CASES = [
    ("navion", ["--aircraft", "navion"], True),
    ("f16", ["--aircraft", "f16", "--class", "IV"], True),
    (
        "b747-derivatives",
        ["--derivatives", str(ROOT / "docs" / "b747-derivatives.toml")],
        False,
    ),
]
TIMEOUT = 60.0
CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--hide-scrollbars",
    "--remote-debugging-pipe",
]


class Browser:
    """Chromium with the DevTools protocol on file descriptors 3 (commands) and 4
    (replies and events), messages separated by NUL."""

    def __init__(self, profile):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        # In the child, the two ends become fds 3 and 4 (moved out of the way first, in
        # case either already is 3 or 4); the pipes' own fds close on exec.
        def wire():
            r = fcntl.fcntl(to_browser_r, fcntl.F_DUPFD, 10)
            w = fcntl.fcntl(from_browser_w, fcntl.F_DUPFD, 10)
            os.dup2(r, 3)
            os.dup2(w, 4)

        self.process = subprocess.Popen(
            ["chromium", *CHROMIUM_FLAGS, f"--user-data-dir={profile}", "about:blank"],
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            preexec_fn=wire,
            close_fds=False,
        )
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def send(self, method, params=None, session=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        reply = self.wait(lambda m: m.get("id") == self.next_id)
        if "error" in reply:
            sys.exit(f"FAIL: {method}: {reply['error']}")
        return reply.get("result", {})

    def wait(self, accept, timeout=TIMEOUT):
        """Reads messages until `accept` takes one; events on the way are kept."""
        deadline = time.monotonic() + timeout
        while True:
            while b"\0" in self.buffer:
                raw, self.buffer = self.buffer.split(b"\0", 1)
                message = json.loads(raw)
                if "method" in message:
                    self.events.append(message)
                if accept(message):
                    return message
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self.from_browser], [], [], left)[0]:
                sys.exit(f"FAIL: Chromium did not answer within {timeout} s")
            chunk = os.read(self.from_browser, 1 << 20)
            if not chunk:
                sys.exit("FAIL: Chromium closed the DevTools pipe")
            self.buffer += chunk

    def close(self):
        try:
            self.send("Browser.close")
        except SystemExit:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()


def problems_of(events, session):
    """Console messages, exceptions and log entries of level warning or error."""
    found = []
    for e in events:
        if e.get("sessionId") != session:
            continue
        p = e.get("params", {})
        if e["method"] == "Runtime.consoleAPICalled" and p.get("type") in ("error", "warning", "assert"):
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))
            found.append(f"console.{p['type']}: {text}")
        elif e["method"] == "Runtime.exceptionThrown":
            d = p["exceptionDetails"]
            found.append(f"exception: {d.get('exception', {}).get('description') or d.get('text')}")
        elif e["method"] == "Log.entryAdded" and p["entry"]["level"] in ("error", "warning"):
            entry = p["entry"]
            found.append(f"log {entry['level']} ({entry['source']}): {entry['text']} {entry.get('url', '')}")
    return found


PAGE_FACTS = """JSON.stringify({
  sections: Array.from(document.querySelectorAll('section')).map(s => s.id),
  svgs: Array.from(document.querySelectorAll('svg')).map(s => {
    const r = s.getBoundingClientRect();
    return [r.width, r.height, s.querySelectorAll('path, polyline, rect, circle, line, text').length];
  }),
  tables: document.querySelectorAll('table').length,
  external: Array.from(document.querySelectorAll('[src], [href]')).map(e => e.getAttribute('src') || e.getAttribute('href')),
  scripts: document.querySelectorAll('script').length,
  height: document.documentElement.scrollHeight,
})"""


def check_page(browser, case, page, with_handling, screenshots):
    target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
    session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    for domain in ("Runtime", "Log", "Page"):
        browser.send(f"{domain}.enable", session=session)
    browser.send("Emulation.setDeviceMetricsOverride", {"width": 1280, "height": 900, "deviceScaleFactor": 1, "mobile": False}, session=session)
    browser.send("Page.navigate", {"url": page.as_uri()}, session=session)
    browser.wait(lambda m: m.get("method") == "Page.loadEventFired" and m.get("sessionId") == session)
    facts = json.loads(
        browser.send("Runtime.evaluate", {"expression": PAGE_FACTS, "returnByValue": True}, session=session)["result"]["value"]
    )
    shot = browser.send("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": True,
                                                   "clip": {"x": 0, "y": 0, "width": 1280, "height": min(facts["height"], 16000), "scale": 1}}, session=session)
    png = base64.b64decode(shot["data"])
    problems = problems_of(browser.events, session)
    missing = [s for s in SECTIONS if s not in facts["sections"]]
    if missing:
        problems.append(f"sections missing: {missing} (the page has {facts['sections']})")
    # The root plot, the handling chart (where rated) and at least four mode responses.
    least = 1 + (1 if with_handling else 0) + 4
    if len(facts["svgs"]) < least:
        problems.append(f"{len(facts['svgs'])} plots, expected at least {least}")
    for i, (w, h, shapes) in enumerate(facts["svgs"]):
        if w < 100 or h < 100 or shapes < 10:
            problems.append(f"plot {i + 1} is not drawn: {w:.0f} x {h:.0f} px, {shapes} shapes")
    if facts["tables"] < 5:
        problems.append(f"{facts['tables']} tables")
    if facts["external"] or facts["scripts"]:
        problems.append(f"external references {facts['external']}, {facts['scripts']} scripts")
    image = Image.open(io.BytesIO(png)).convert("RGB")
    colours = image.getcolors(maxcolors=1 << 20)
    total = image.width * image.height
    ink = sum(n for n, c in colours if sum(c) < 600) if colours else total
    if colours is not None and len(colours) < 16:
        problems.append(f"the screenshot is blank: {len(colours)} colours")
    if ink < 0.01 * total:
        problems.append(f"the screenshot is almost blank: {100 * ink / total:.2f} % ink")
    if screenshots:
        (screenshots / f"{case}.png").write_bytes(png)
    browser.send("Target.closeTarget", {"targetId": target})
    if problems:
        sys.exit(f"FAIL {case} ({page}):\n  " + "\n  ".join(problems))
    print(
        f"ok {case:<17} {len(facts['sections'])} sections, {facts['tables']} tables, "
        f"{len(facts['svgs'])} plots, {image.width} x {image.height} px screenshot, "
        f"{100 * ink / total:.1f} % ink, no console or log errors"
    )


def main():
    sixdof = sys.argv[1]
    screenshots = Path(sys.argv[2]) if len(sys.argv) > 2 else None
    if screenshots:
        screenshots.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        browser = Browser(tmp / "profile")
        try:
            for case, source, with_handling in CASES:
                page = tmp / f"{case}.html"
                result = subprocess.run([sixdof, "analyze", "--html", str(page), *source],
                                        capture_output=True, text=True, timeout=600)
                if result.returncode != 0:
                    sys.exit(f"FAIL {case}: sixdof analyze --html exited {result.returncode}:\n{result.stderr}")
                check_page(browser, case, page, with_handling, screenshots)
        finally:
            browser.close()
    print(f"{len(CASES)} passed, 0 failed")


if __name__ == "__main__":
    main()
