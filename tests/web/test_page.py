"""The page (docs/web.md) in headless Chromium through selenium: it loads without a console
error, a scripted drag walks and its state equals `spacewalk walk --script`'s, trace() equals
`spacewalk trace` byte for byte, a link restores the view, a bad file and a bad link give the
CLI's message in the page.

usage: test_page.py WEB_DIR SPACEWALK_BIN TEST_NAME   (TEST_NAME: one of TESTS, or "all")
"""
import functools
import http.server
import json
import os
import subprocess
import sys
import tempfile
import threading
import time
import urllib.parse

from selenium import webdriver
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.chrome.service import Service

# Agreement of the page's state with the CLI's (both run the library; the browser's libm
# and the native one may differ in the last bits of sin and cos).
STATE_TOLERANCE = 1e-9
# How long the page may take to become ready on a loaded machine (not a performance check).
READY_SECONDS = 120


class Quiet(http.server.SimpleHTTPRequestHandler):
    extensions_map = dict(http.server.SimpleHTTPRequestHandler.extensions_map,
                          **{".wasm": "application/wasm", ".js": "text/javascript"})

    def log_message(self, *args):
        pass


def serve(folder):
    server = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(Quiet, directory=folder))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server, f"http://127.0.0.1:{server.server_address[1]}/index.html"


def browser(profile):
    o = webdriver.ChromeOptions()
    o.binary_location = "/usr/bin/chromium"
    for a in ("--headless=new", "--no-sandbox", "--use-angle=swiftshader",
              "--enable-unsafe-swiftshader", "--disable-background-networking",
              "--disable-component-update", "--disable-sync", "--no-first-run",
              "--disable-quic", "--disable-dev-shm-usage", "--window-size=1000,760",
              f"--user-data-dir={profile}"):
        o.add_argument(a)
    o.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)


class Page:
    def __init__(self, driver, url):
        self.d = driver
        self.open(url)

    def open(self, url):
        self.d.get(url)
        self.d.set_script_timeout(READY_SECONDS)
        self.d.execute_async_script(
            "const done = arguments[arguments.length - 1];"
            "window.spacewalk.ready.then(() => done(true), (e) => done(String(e)));")

    def call(self, expr, *args):
        """Await a promise of window.spacewalk; returns {ok, value | error}."""
        return self.d.execute_async_script(
            "const done = arguments[arguments.length - 1];"
            f"Promise.resolve().then(() => {expr})"
            ".then((v) => done({ok: true, value: v}), (e) => done({ok: false, error: e.message}));",
            *args)

    def value(self, expr, *args):
        r = self.call(expr, *args)
        if not r["ok"]:
            raise AssertionError(f"{expr}: {r['error']}")
        return r["value"]

    def message(self):
        m = self.d.find_element(By.ID, "message")
        return m.text if m.is_displayed() else ""

    def severe_logs(self):
        return [e for e in self.d.get_log("browser") if e["level"] == "SEVERE"]


def cli(bin_, *args, ok=True):
    r = subprocess.run([bin_, *args], capture_output=True, text=True)
    if ok and r.returncode != 0:
        raise AssertionError(f"spacewalk {' '.join(args)}: {r.stderr}")
    return r


def assert_close(a, b, what, tol=STATE_TOLERANCE):
    if isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{what}: {a} vs {b}"
        for i, (x, y) in enumerate(zip(a, b)):
            assert_close(x, y, f"{what}[{i}]", tol)
    else:
        assert abs(a - b) <= tol, f"{what}: {a} vs {b} (differ by {abs(a - b)})"


def assert_same_view(page_state, cli_state):
    assert page_state["mesh"] == cli_state["mesh"], (page_state["mesh"], cli_state["mesh"])
    assert page_state["face"] == cli_state["face"], (page_state["face"], cli_state["face"])
    for key in ("barycentric", "point", "rotation"):
        assert_close(page_state[key], cli_state[key], key)


def cli_walk_state(bin_, mesh, script_lines, tmp):
    script = os.path.join(tmp, "drag.script")
    with open(script, "w") as f:
        f.write("\n".join(script_lines) + "\n")
    out = os.path.join(tmp, "walk")
    cli(bin_, "walk", mesh, "--script", script, "-o", out, "--no-mp4", "-q", "--size", "64x48",
        "--force")
    with open(os.path.join(out, "state.json")) as f:
        return json.load(f)


# ---- the tests ---------------------------------------------------------------------------

# What the canvas shows once a frame is drawn: distinct colours of a 64×64 sample, the share
# of pixels unlike the top-left corner (the background), whether the centre is unlike it.
CANVAS_PIXELS = """
new Promise((done) => {
  const wait = () => window.spacewalk.timing().frames > 0 ? done() : requestAnimationFrame(wait);
  wait();
}).then(() => {
  const c = document.getElementById("canvas"), n = 64;
  const t = document.createElement("canvas");
  t.width = t.height = n;
  const g = t.getContext("2d");
  g.drawImage(c, 0, 0, n, n);
  const d = g.getImageData(0, 0, n, n).data;
  const key = (i) => (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
  const bg = key(0), colours = new Set();
  let covered = 0;
  for (let i = 0; i < d.length; i += 4) {
    colours.add(key(i));
    if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 24)
      covered++;
  }
  const mid = ((n / 2) * n + n / 2) * 4;
  return {colours: colours.size, covered: covered / (n * n), centre_differs: key(mid) !== bg};
})"""


def test_loads(page, bin_, tmp):
    """The page becomes ready on the torus with no console error, says where it is, and the
    canvas shows the torus."""
    s = page.value("window.spacewalk.state()")
    assert s["mesh"] == "torus", s
    assert len(s["barycentric"]) == 3 and len(s["point"]) == 3, s
    status = page.d.find_element(By.ID, "status").text
    assert status.startswith("torus | surface in R^3 | triangle "), status
    shapes = page.d.execute_script(
        "return [...document.querySelectorAll('#shape option')].map(o => o.value)")
    listed = [s["name"] for s in json.loads(cli(bin_, "shapes", "--json").stdout)]
    assert shapes == listed, (shapes, listed)
    errors = page.severe_logs()
    assert not errors, errors
    # The renderer drew the torus: many colours (shading), and the middle of the canvas,
    # where the walker's face is, is not the background of the corners.
    pixels = page.value(CANVAS_PIXELS)
    assert pixels["colours"] > 50, pixels
    assert pixels["centre_differs"], pixels
    assert 0.05 < pixels["covered"] < 0.98, pixels
    page.d.get_screenshot_as_file(os.path.join(tmp, "page.png"))


def test_drag(page, bin_, tmp):
    """A drag across the canvas walks, and the same steps in `spacewalk walk` end in the same
    view state; so do the API's heading, place and walk."""
    before = page.value("window.spacewalk.state()")
    canvas = page.d.find_element(By.ID, "canvas")
    chain = ActionChains(page.d).move_to_element(canvas).click_and_hold()
    for dx, dy in [(20, 0)] * 6 + [(0, -15)] * 5 + [(-10, 10)] * 4:
        chain = chain.move_by_offset(dx, dy)
    chain.release().perform()
    steps = page.d.execute_script("return window.spacewalk.steps()")
    assert len(steps) >= 10, steps
    after = page.value("window.spacewalk.state()")
    moved = sum((a - b) ** 2 for a, b in zip(after["point"], before["point"])) ** 0.5
    assert moved > 0.05, f"the drag moved the walker by {moved} only"
    lines = [f"step {dx!r} {dy!r}" for dx, dy in steps]
    assert_same_view(after, cli_walk_state(bin_, "torus", lines, tmp))

    page.value("window.spacewalk.load('klein-bottle')")
    page.value("window.spacewalk.place(17, [0.2, 0.3, 0.5])")
    page.value("window.spacewalk.heading(40)")
    for _ in range(8):
        page.value("window.spacewalk.walk(0.05, 0.02)")
    lines = ["start 17 0.2 0.3 0.5", "heading 40"] + ["step 0.05 0.02"] * 8
    assert_same_view(page.value("window.spacewalk.state()"),
                     cli_walk_state(bin_, "klein-bottle", lines, tmp))
    assert not page.severe_logs(), page.severe_logs()


def first_difference(a, b):
    for n, (x, y) in enumerate(zip(a.splitlines(), b.splitlines()), 1):
        if x != y:
            return f"line {n}: {x.strip()!r} vs {y.strip()!r}"
    return f"lengths {len(a)} vs {len(b)}"


def test_trace(page, bin_, tmp):
    """trace() is `spacewalk trace`'s JSON byte for byte: the page and the CLI build the same
    meshes and walk them with the same arithmetic (core/math.hpp, Eigen's SSE2 path in both),
    on surfaces in R^3 and R^4 whose shapes use sin, cos, atan2, pow and complex division, and
    on a long torus walk that passes close enough to triangle corners to tell a bit apart."""
    cases = [("torus", "0:0.3,0.3,0.4", 30, 40), ("klein-bottle", "101:0.6,0.25,0.15", -12.7, 2.5),
             ("boy", "7:0.2,0.5,0.3", 64, 3), ("fermat", "0:0.3,0.3,0.4", 10, 1.5),
             ("spun-trefoil", "0:0.3,0.3,0.4", 30, 20), ("projective-plane", "5:0.4,0.4,0.2", 5, 4)]
    for mesh, start, angle, length in cases:
        page.value("window.spacewalk.load(arguments[0])", mesh)
        text = page.value("window.spacewalk.traceText({start: arguments[0], angle: arguments[1],"
                          " length: arguments[2]})", start, angle, length)
        out = os.path.join(tmp, f"{mesh}.json")
        cli(bin_, "trace", mesh, "--start", start, "--angle", str(angle), "--length",
            str(length), "-o", out, "--force")
        with open(out) as f:
            expected = f.read()
        want = json.loads(expected)
        assert want["crossings"] > 5, (mesh, want["crossings"])
        assert text == expected, f"{mesh}: {first_difference(text, expected)}"
        obj = page.value("window.spacewalk.trace({start: arguments[0], angle: arguments[1],"
                         " length: arguments[2]})", start, angle, length)
        assert obj == want, mesh


def test_link(page, bin_, tmp):
    """The address bar is a link to the view: opened in a fresh page it restores it."""
    page.value("window.spacewalk.load('klein-bottle:res=40x20')")
    page.value("window.spacewalk.script('mode smooth')")
    page.value("window.spacewalk.place(3, [0.5, 0.25, 0.25])")
    page.value("window.spacewalk.heading(25)")
    for _ in range(5):
        page.value("window.spacewalk.walk(0.04, 0.03)")
    want = page.value("window.spacewalk.state()")
    url = page.d.current_url
    frag = json.loads(urllib.parse.unquote(urllib.parse.urlparse(url).fragment))
    assert frag["mesh"] == "klein-bottle:res=40x20" and frag["face"] == want["face"], frag
    page.d.get("about:blank")
    page.open(url)
    got = page.value("window.spacewalk.state()")
    assert_same_view(got, want)
    assert got["settings"]["mode"] == "smooth", got["settings"]
    assert page.d.find_element(By.ID, "mode").get_attribute("value") == "smooth"
    # A bare spec is a link too.
    page.open(url.split("#")[0] + "#sphere")
    assert page.value("window.spacewalk.state()")["mesh"] == "sphere"
    assert not page.message()
    assert not page.severe_logs(), page.severe_logs()


OCTAHEDRON = ("OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
              "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n")
FORGET_FILES = ("new Promise((ok) => { const q = indexedDB.deleteDatabase('spacewalk-files');"
                " q.onsuccess = q.onerror = q.onblocked = () => ok(true); })")


def test_link_to_file(page, bin_, tmp):
    """A link to a file of your own reopens in the browser that opened the file; a browser that
    never saw it names the file, keeps the link, and restores the view once the file is opened."""
    page.value("window.spacewalk.loadText('octa.off', arguments[0])", OCTAHEDRON)
    page.value("window.spacewalk.place(2, [0.5, 0.3, 0.2])")
    page.value("window.spacewalk.heading(35)")
    for _ in range(4):
        page.value("window.spacewalk.walk(0.05, 0.01)")
    want = page.value("window.spacewalk.state()")
    url = page.d.current_url
    assert json.loads(urllib.parse.unquote(urllib.parse.urlparse(url).fragment))["mesh"] == \
        "octa.off"
    page.d.get("about:blank")
    page.open(url)
    assert_same_view(page.value("window.spacewalk.state()"), want)
    assert not page.message(), page.message()
    # Forget the file, as a colleague's browser would not have it.
    page.value(FORGET_FILES)
    page.d.get("about:blank")
    page.open(url)
    m = page.message()
    assert "octa.off" in m and "open it" in m, m
    assert page.value("window.spacewalk.state()")["mesh"] == "torus"
    assert page.d.current_url == url, "the waiting link left the address bar"
    page.value("window.spacewalk.loadText('octa.off', arguments[0])", OCTAHEDRON)
    assert_same_view(page.value("window.spacewalk.state()"), want)
    assert not page.message(), page.message()
    assert page.d.current_url != url or page.value("window.spacewalk.link()") == url
    assert not page.severe_logs(), page.severe_logs()


def test_bad_input(page, bin_, tmp):
    """A bad file rejects with the CLI's line, shows it and keeps the mesh; so does a bad link."""
    bad = "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 9\n"
    path = os.path.join(tmp, "broken.off")
    with open(path, "w") as f:
        f.write(bad)
    r = subprocess.run([bin_, "info", "broken.off"], capture_output=True, text=True, cwd=tmp)
    assert r.returncode != 0
    line = r.stderr.strip()
    assert line.startswith("spacewalk: error: "), line
    expected = line[len("spacewalk: error: "):]
    got = page.call("window.spacewalk.loadText('broken.off', arguments[0])", bad)
    assert not got["ok"] and got["error"] == expected, (got, expected)
    assert page.message() == expected, page.message()
    assert page.value("window.spacewalk.state()")["mesh"] == "torus"
    assert page.d.find_element(By.ID, "status").text.startswith("torus |")
    # A good file then loads, under its name.
    page.value("window.spacewalk.loadText('tri.off', arguments[0])",
               "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    assert page.value("window.spacewalk.state()")["mesh"] == "tri.off"
    assert not page.message()
    # A bad shape spec and a bad link: one message in the page, the page still walks.
    r = cli(bin_, "info", "torus:R=abc", ok=False)
    got = page.call("window.spacewalk.load('torus:R=abc')")
    assert not got["ok"] and "spacewalk: error: " + got["error"] == r.stderr.strip(), (got, r.stderr)
    base = page.d.current_url.split("#")[0]
    for frag, says in [("#%7Bnot json", "not valid JSON"), ("#nosuchshape", "nosuchshape"),
                       ("#" + urllib.parse.quote('{"spacewalk_view_state":1,"mesh":"torus",'
                                                '"face":99999999,"barycentric":[1,1,1]}'),
                        "99999999")]:
        page.d.get("about:blank")
        page.open(base + frag)
        m = page.message()
        assert m.startswith("this link cannot be opened: ") and says in m, (frag, m)
        assert page.value("window.spacewalk.state()")["mesh"] == "torus"
        page.value("window.spacewalk.walk(0.1, 0)")
    page.d.get_screenshot_as_file(os.path.join(tmp, "bad-link.png"))


TESTS = {f.__name__[len("test_"):]: f for f in
         (test_loads, test_drag, test_trace, test_link, test_link_to_file, test_bad_input)}


def main():
    web, bin_, name = sys.argv[1:4]
    bin_ = os.path.abspath(bin_)
    if not os.path.exists(os.path.join(web, "spacewalk.wasm")):
        print(f"{web}/spacewalk.wasm is missing (./dev web builds it)", file=sys.stderr)
        return 1
    shots = os.environ.get("SPACEWALK_WEB_SHOTS")
    server, url = serve(web)
    failed = 0
    for n, f in TESTS.items():
        if name not in ("all", n):
            continue
        with tempfile.TemporaryDirectory() as tmp:
            d = browser(os.path.join(tmp, "profile"))
            try:
                f(Page(d, url), bin_, shots or tmp)
                print(f"ok   {n}")
            except Exception as e:
                failed += 1
                print(f"FAIL {n}: {e}")
            finally:
                d.quit()
    server.shutdown()
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
