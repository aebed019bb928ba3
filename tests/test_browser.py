"""The Rerun web viewer in a real browser: Debian's headless Chromium, driven by Playwright with the
system browser (no browser download), on SwiftShader's WebGL (WebGPU under SwiftShader crashes the
viewer, so ``zoo replay`` prints the ``&renderer=webgl`` URL for such machines)."""

from __future__ import annotations

import base64
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from PIL import Image
from playwright.sync_api import sync_playwright

from tests.conftest import ROOT, run_zoo, wait_http
from tests.postgres import free_port

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
FLAGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
VIEWPORT = {"width": 1400, "height": 900}


def _panels(shot: Path) -> dict[str, np.ndarray]:
    """The blueprint's regions (zoo/see/record.py): camera top left, 3D scene bottom left, the reward,
    action and episode plots stacked on the right; title bar and time panel left out."""
    px = np.asarray(Image.open(shot).convert("RGB")).astype(int)
    h, w, _ = px.shape
    top, mid, bottom, half = int(0.06 * h), int(0.52 * h), int(0.95 * h), w // 2
    return {"camera": px[top:mid, :half], "scene": px[mid:bottom, :half], "plots": px[top:bottom, half:]}


def _coloured(region: np.ndarray) -> float:
    """Share of saturated pixels: the camera frame's green sky and the plots' lines, not the white
    panels, grey grid lines or black text."""
    return float(np.mean(region.max(axis=2) - region.min(axis=2) > 60))


def _blue(region: np.ndarray) -> float:
    """Share of blue pixels, however lit: the Fetch arm's links (its geoms' rgba 0.086 0.506 0.767)."""
    return float(np.mean((region[..., 2] - region[..., 0] > 60) & (region[..., 2] - region[..., 1] > 20)))


def _drawn(panels: dict[str, np.ndarray]) -> bool:
    """Every panel drawn, measured on screenshots here: camera 0.55 saturated when drawn (0 while it
    loads), the 3D scene 0.0016 blue (0 when the arm was white), the plots 0.009 (0.005 while the
    first step is all they show)."""
    return (_coloured(panels["camera"]) > 0.3 and _blue(panels["scene"]) > 0.001
            and _coloured(panels["plots"]) > 0.007)


def test_web_viewer_draws_a_fetch_recording_in_headless_chromium(tmp_path: Path) -> None:
    trained = run_zoo("train", "fetch-reach", "--steps", "300", "--runs-dir", str(tmp_path), "--quiet")
    assert trained.returncode == 0, trained.stderr[-2000:]
    run = trained.stdout.strip().splitlines()[-1]
    recorded = run_zoo("record", run, "--episodes", "2")
    assert recorded.returncode == 0, recorded.stderr[-2000:]
    port, data = free_port(), free_port()
    viewer = subprocess.Popen([sys.executable, "-m", "zoo.cli", "replay", run, "--web", "--port", str(port),
                               "--data-port", str(data)], cwd=ROOT, stdout=subprocess.PIPE, text=True)
    shot = tmp_path / "viewer.png"
    try:
        printed = [viewer.stdout.readline() for _ in range(2)]
        url = re.search(r"(http://\S+&renderer=webgl)", printed[1]).group(1)
        assert wait_http(f"http://127.0.0.1:{port}/") == 200
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
            page = browser.new_page(viewport=VIEWPORT)
            # "commit", not "load": the viewer's wasm took over Playwright's 30 s to load with a core
            # shared; the polling below waits for what matters, the drawn panels
            page.goto(url, wait_until="commit", timeout=120_000)
            cdp = page.context.new_cdp_session(page)
            deadline = time.monotonic() + 240  # about a minute here; the viewer compiles its shaders
            while True:
                time.sleep(3)
                # Chrome's own capture (DevTools protocol), not page.screenshot: Playwright's waits for
                # web fonts first, and ran past 30 s, then 120 s, with the cores busy beside training
                # runs; the deadline above is the bound
                shot.write_bytes(base64.b64decode(cdp.send("Page.captureScreenshot", {"format": "png"})["data"]))
                panels = _panels(shot)
                if _drawn(panels) or time.monotonic() > deadline:
                    break
            text = page.inner_text("body")
            browser.close()
    finally:
        viewer.terminate()
        viewer.communicate(timeout=30)
    assert not re.search(r"panicked|crashed|createBuffer failed", text, re.I), text[:500]
    assert _coloured(panels["camera"]) > 0.3, "the camera panel shows no frame"
    assert _blue(panels["scene"]) > 0.001, "the 3D scene shows no blue Fetch arm"
    assert _coloured(panels["plots"]) > 0.007, "the reward, action and episode plots are empty"
