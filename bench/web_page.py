"""The page's budgets (docs/BENCHMARKS.md, "Web page"): the size of spacewalk.wasm +
spacewalk.js; the time from navigation to the first frame of the torus (performance.now() of
the page's first drawn frame), in fresh headless Chromium sessions; the mean time of a
walk() step on the 1M-face torus of bench_step, called from JavaScript, against the native
app::Session::step of bench_session (BM_SessionStep, same mesh, step and turns).

usage: /usr/bin/python3 bench/web_page.py OUT_WEB [BENCH_SESSION_EXE]   (prints JSON)
"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "web"))
import test_page  # noqa: E402  (the browser and the server of the tests)

LOADS = 3
STEPS = 5000

STEP_JS = """window.spacewalk.load("torus:R=1,r=0.4,res=1000x500").then(() => {
  const n = arguments[0], walks = [];
  let heading = 0;
  for (let i = 0; i < n; i++) {
    heading += 0.05 * Math.sin(0.7 * i);  // bench_session.cpp turns the same way
    walks.push([0.006 * Math.cos(heading), 0.006 * Math.sin(heading)]);
  }
  return window.spacewalk.stepMany(walks);
})"""


def main():
    web = sys.argv[1]
    out = {"wasm_bytes": os.path.getsize(os.path.join(web, "spacewalk.wasm")),
           "js_bytes": os.path.getsize(os.path.join(web, "spacewalk.js"))}
    out["wasm_plus_js_mb"] = (out["wasm_bytes"] + out["js_bytes"]) / 1e6
    server, url = test_page.serve(web)
    firsts = []
    for _ in range(LOADS):
        with tempfile.TemporaryDirectory() as tmp:
            d = test_page.browser(os.path.join(tmp, "profile"))
            try:
                page = test_page.Page(d, url)
                page.value(test_page.CANVAS_PIXELS)
                firsts.append(d.execute_script("return window.spacewalk.timing().firstFrameMs"))
                if _ == 0:
                    ms = page.value(STEP_JS, STEPS)
                    out["page_step_mean_us"] = 1000 * ms / STEPS
            finally:
                d.quit()
    server.shutdown()
    out["first_frame_ms"] = sorted(firsts)
    if len(sys.argv) > 2:
        r = subprocess.run([sys.argv[2], "--benchmark_format=json"], capture_output=True,
                           text=True, check=True)
        native = json.loads(r.stdout)["benchmarks"][0]["mean_us"]
        out["native_step_mean_us"] = native
        out["page_over_native"] = out["page_step_mean_us"] / native
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
