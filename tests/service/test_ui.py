"""The page at ``GET /ui/`` in a real browser, and the JSON endpoints it reads.

Debian's ``chromium`` + ``chromium-driver`` (scripts/install-system-deps.sh) driven by
Selenium against a live ``multigrasp serve`` over HTTP: no browser is downloaded at test time.
Without a GPU, WebGL runs on SwiftShader (``--enable-unsafe-swiftshader`` opts into it, as
Chromium asks for trusted content). One server (API key + outcome storage on) and one
browser serve every test here; a second, short-lived server checks ``MULTIGRASP_UI=false``.

Set ``MULTIGRASP_UI_SCREENSHOT=docs/ui.png`` to write the README's screenshot.
"""

from __future__ import annotations

import base64
import io
import os
import shutil
import time
from pathlib import Path

import httpx
import numpy as np
import pytest
from helpers.paths import ROOT
from helpers.server import start_server
from prometheus_client.parser import text_string_to_metric_families

KEY = "ui-test-key-" + "u" * 20
WRONG_KEY = "not-the-key-" + "w" * 20
RECENT = 6
RECENT_POINTS = 8000
CHROMIUM = next(
    (p for p in ("/usr/lib/chromium/chromium", shutil.which("chromium") or "") if p and os.path.exists(p)),
    None,
)
CHROMEDRIVER = shutil.which("chromedriver")
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--enable-unsafe-swiftshader",
    "--window-size=1440,900",
    "--hide-scrollbars",
]


def auth(key: str = KEY) -> dict[str, str]:
    return {"Authorization": f"Bearer {key}"}


@pytest.fixture(scope="module")
def ui_server(request, tmp_path_factory):
    # the README's picture shows the shipped model; the checks run on the suite's quick model
    shipped = ROOT / "models" / "default.pt"
    model = shipped if os.environ.get("MULTIGRASP_UI_SCREENSHOT") else request.getfixturevalue("model_path")
    d = tmp_path_factory.mktemp("ui")
    srv = start_server(
        model,
        d,
        env={
            "MULTIGRASP_API_KEY": KEY,
            "MULTIGRASP_OUTCOMES": "true",
            "MULTIGRASP_DATA_DIR": str(d / "data"),
            "MULTIGRASP_UI_RECENT": str(RECENT),
            "MULTIGRASP_UI_RECENT_POINTS": str(RECENT_POINTS),
        },
    )
    yield srv
    srv.stop()


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    if CHROMIUM is None or CHROMEDRIVER is None:
        pytest.fail(
            "chromium and chromium-driver are missing: run scripts/install-system-deps.sh (make system)"
        )
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service

    opts = Options()
    opts.binary_location = CHROMIUM
    for flag in [*FLAGS, f"--user-data-dir={tmp_path_factory.mktemp('chromium-profile')}"]:
        opts.add_argument(flag)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=opts)
    driver.set_page_load_timeout(30)
    yield driver
    driver.quit()


# ------------------------------------------------------------------------------ helpers
def by_id(driver, name: str):
    from selenium.webdriver.common.by import By

    return driver.find_element(By.ID, name)


def css(driver, selector: str):
    from selenium.webdriver.common.by import By

    return driver.find_elements(By.CSS_SELECTOR, selector)


def wait(driver, predicate, timeout: float = 30.0, what: str = "condition"):
    """Poll ``predicate``; an element the page re-rendered meanwhile (the polled panels) is looked up again."""
    from selenium.common.exceptions import StaleElementReferenceException
    from selenium.webdriver.support.ui import WebDriverWait

    return WebDriverWait(
        driver, timeout, poll_frequency=0.1, ignored_exceptions=(StaleElementReferenceException,)
    ).until(lambda d: predicate(d), f"waiting for {what}")


def click(driver, selector: str) -> None:
    """Click the element ``selector`` names, looking it up again if the page re-rendered it meanwhile."""
    wait(driver, lambda d: css(d, selector)[0].click() or True, timeout=10, what=f"a click on {selector}")


def severe(driver) -> list[dict]:
    """Console errors (uncaught exceptions, failed loads) since the last call."""
    return [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]


def open_page(driver, srv, key: str | None = KEY) -> None:
    """A fresh page: no key stored, then (if ``key``) the key typed into the form as a person would."""
    driver.get(f"{srv.url}/ui/")
    driver.execute_script("sessionStorage.clear()")
    driver.refresh()
    wait(driver, lambda d: by_id(d, "key-section").is_displayed(), what="the key form")
    if key is not None:
        by_id(driver, "key-input").send_keys(key)
        by_id(driver, "key-submit").click()
        wait(
            driver,
            lambda d: d.find_element("tag name", "body").get_attribute("data-ready") == "true",
            what="the page to connect",
        )


def show_example(driver, top_k: int = 10, max_scored: int | None = None) -> str:
    """Run the bundled example scene through the page (``max_scored`` typed in if given); the
    request id it shows."""
    before = by_id(driver, "view").get_attribute("data-request-id") or ""
    for name, value in (("opt-topk", top_k), ("opt-maxscored", max_scored)):
        if value is not None:
            field = by_id(driver, name)
            field.clear()
            field.send_keys(str(value))
    by_id(driver, "example").click()
    return wait_for_new_request(driver, before, "the example's grasps")


def wait_for_new_request(driver, before: str, what: str, timeout: float = 90.0) -> str:
    """Wait until the view shows a request other than ``before``; its id."""

    def shown(d) -> str | None:
        view = by_id(d, "view")
        rid = view.get_attribute("data-request-id") or ""
        return rid if rid not in ("", before) and view.get_attribute("data-state") == "ready" else None

    return wait(driver, shown, timeout=timeout, what=what)


def image(png: bytes) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.float64)


# ------------------------------------------------------------------------------ browser tests
def test_page_loads_without_console_errors(ui_server, browser):
    open_page(browser, ui_server)
    wait(browser, lambda d: css(d, '#health dd[data-key="model"]'), what="the health panel")
    health = {e.get_attribute("data-key"): e.text for e in css(browser, "#health dd")}
    model = httpx.get(f"{ui_server.url}/model", headers=auth()).json()
    assert health["model"].startswith(f"{model['name']} {model['version']}")
    # the type toggles come from GET /gripper, in the spec's order
    types = [e.get_attribute("data-type") for e in css(browser, "#legend input")]
    assert types == model["gripper"]["types"]
    assert not by_id(browser, "banner").is_displayed()
    assert severe(browser) == []


def test_example_scene_renders_the_ranked_grippers(ui_server, browser):
    open_page(browser, ui_server)
    empty = image(by_id(browser, "view").screenshot_as_png)
    rid = show_example(browser, top_k=8)
    view = by_id(browser, "view")
    entry = httpx.get(f"{ui_server.url}/requests/recent/{rid}", headers=auth()).json()
    assert 0 < len(entry["grasps"]) <= 8
    assert entry["options"]["max_scored"] == 64  # the page sends the service's default budget
    assert int(view.get_attribute("data-grippers")) == len(entry["grasps"])
    assert int(view.get_attribute("data-grippers-total")) == len(entry["grasps"])
    assert len(css(browser, "#grasps tbody tr")) == len(entry["grasps"])
    # the display cloud is bounded and downsampled from the preprocessed scene
    assert entry["cloud"]["points"] == min(RECENT_POINTS, entry["cloud"]["points_total"])
    assert entry["cloud"]["points_total"] > RECENT_POINTS
    time.sleep(0.3)  # one animation frame after the last draw
    shot = image(view.screenshot_as_png)
    grey = shot.mean(axis=2)
    assert grey.std() > 12.0, f"the 3D view looks blank (pixel std {grey.std():.1f})"
    changed = (np.abs(shot - empty).sum(axis=2) > 30).mean()
    assert changed > 0.03, f"only {changed:.1%} of the view changed after drawing the scene"
    # the best grasp: selecting it shows its probability; the README screenshot shows that state
    click(browser, '#grasps tbody tr[data-grasp-id="0"]')
    assert f"{entry['grasps'][0]['probability']:.3f}" in by_id(browser, "selected").text
    assert severe(browser) == []
    out = os.environ.get("MULTIGRASP_UI_SCREENSHOT")
    if out:
        time.sleep(2.5)  # one health poll after the detection
        Path(ROOT / out).parent.mkdir(parents=True, exist_ok=True)
        browser.save_screenshot(str(ROOT / out))


def test_the_scoring_budget_typed_into_the_page_reaches_the_service(ui_server, browser):
    """``max_scored`` from the options form: a small budget scores at most that many crops and
    counts the rest; 0 scores every feasible candidate."""
    open_page(browser, ui_server)
    small = httpx.get(
        f"{ui_server.url}/requests/recent/{show_example(browser, max_scored=4)}", headers=auth()
    ).json()
    every = httpx.get(
        f"{ui_server.url}/requests/recent/{show_example(browser, max_scored=0)}", headers=auth()
    ).json()
    assert small["options"]["max_scored"] == 4 and every["options"]["max_scored"] == 0
    assert 0 < small["counts"]["cropped_candidates"] <= 4 < small["counts"]["feasible_candidates"]
    assert small["counts"]["not_scored_budget"] > 0 and every["counts"]["not_scored_budget"] == 0
    assert severe(browser) == []


def test_toggling_a_type_hides_its_grippers(ui_server, browser):
    open_page(browser, ui_server)
    rid = show_example(browser, top_k=10)
    grasps = httpx.get(f"{ui_server.url}/requests/recent/{rid}", headers=auth()).json()["grasps"]
    view = by_id(browser, "view")
    total = len(grasps)
    kind = grasps[0]["type"]
    of_kind = sum(g["type"] == kind for g in grasps)
    assert int(view.get_attribute("data-grippers")) == total
    by_id(browser, f"show-type-{kind}").click()
    assert int(view.get_attribute("data-grippers")) == total - of_kind
    hidden = css(browser, "#grasps tbody tr.hidden-type")
    assert {r.get_attribute("data-type") for r in hidden} == {kind} and len(hidden) == of_kind
    by_id(browser, f"show-type-{kind}").click()
    assert int(view.get_attribute("data-grippers")) == total


def test_the_page_asks_for_per_type_or_top_down_lists_and_shows_each_poses_alternatives(ui_server, browser):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select

    open_page(browser, ui_server)
    try:
        Select(by_id(browser, "opt-ranking")).select_by_value("per_type")
        rid = show_example(browser, top_k=30)
        pairs = httpx.get(f"{ui_server.url}/requests/recent/{rid}", headers=auth()).json()["grasps"]
        assert len({g["candidate_index"] for g in pairs}) < len(pairs)  # every (pose, type): poses repeat
        Select(by_id(browser, "opt-ranking")).select_by_value("distinct")
        by_id(browser, "opt-topdown").click()
        rid = show_example(browser, top_k=10)
    finally:  # the next test's page starts from the defaults
        Select(by_id(browser, "opt-ranking")).select_by_value("distinct")
        if by_id(browser, "opt-topdown").is_selected():
            by_id(browser, "opt-topdown").click()
    grasps = httpx.get(f"{ui_server.url}/requests/recent/{rid}", headers=auth()).json()["grasps"]
    assert grasps and len({g["candidate_index"] for g in grasps}) == len(grasps)
    assert all(np.dot(g["approach"], [0, 0, -1]) >= np.cos(np.radians(30.0)) - 1e-9 for g in grasps)
    cells = [
        r.find_element(By.CSS_SELECTOR, "td.alternatives").text for r in css(browser, "#grasps tbody tr")
    ]
    assert cells == [
        " · ".join(f"{t} {g['probabilities'][t]:.2f}" for t in g["feasible_types"] if t != g["type"])
        for g in grasps
    ]
    click(browser, '#grasps tbody tr[data-grasp-id="0"]')
    text = by_id(browser, "selected").text
    assert "tool (TCP)" in text
    for t, p in grasps[0]["probabilities"].items():
        mark = "" if t in grasps[0]["feasible_types"] else " (infeasible)"
        assert f"{t} {p:.3f}{mark}" in text
    assert severe(browser) == []


def test_a_request_made_through_the_sdk_appears_in_the_recent_list(ui_server, browser, scene):
    from multigrasp_client import GraspClient

    open_page(browser, ui_server)
    with GraspClient(ui_server.url, api_key=KEY) as client:
        result = client.detect(scene["clouds"], scene["poses"], top_k=5)
    selector = f'#recent li[data-request-id="{result.request_id}"]'
    wait(browser, lambda d: css(d, selector), timeout=10, what="the SDK's request in the recent list")
    wait(
        browser,
        lambda d: css(d, "#recent li")[0].get_attribute("data-request-id") == result.request_id,
        timeout=5,
        what="the SDK's request first in the list (newest first)",
    )
    click(browser, selector)
    wait(
        browser,
        lambda d: by_id(d, "view").get_attribute("data-request-id") == result.request_id,
        what="the SDK's request in the 3D view",
    )
    assert int(by_id(browser, "view").get_attribute("data-grippers")) == len(result.grasps)


def _depth_png(path: Path) -> tuple[int, int]:
    """A 16-bit depth PNG (mm) of a table 0.7 m below a downward camera with an 8 cm box on it."""
    from PIL import Image

    h, w = 120, 160
    depth = np.full((h, w), 700, np.uint16)
    depth[45:75, 65:95] = 620
    depth[:2] = 0  # a few invalid pixels, as real sensors have
    Image.fromarray(depth).save(path)
    return h, w


def test_dropped_ply_and_depth_png_files_are_detected(ui_server, browser, scene, tmp_path):
    ply = tmp_path / "view0.ply"
    pts = scene["clouds"][0]
    header = f"ply\nformat ascii 1.0\nelement vertex {len(pts)}\n" + "".join(
        f"property float {a}\n" for a in "xyz"
    )
    np.savetxt(ply, pts, fmt="%.6f", header=header + "end_header", comments="")
    png = tmp_path / "depth.png"
    h, w = _depth_png(png)
    open_page(browser, ui_server)
    for path in (ply, png):
        before = by_id(browser, "view").get_attribute("data-request-id") or ""
        chooser = by_id(browser, "file")
        browser.execute_script("arguments[0].value = ''", chooser)
        chooser.send_keys(str(path))
        assert by_id(browser, "intrinsics").is_displayed() == (path.suffix == ".png")
        if path.suffix == ".png":
            for name, value in (("fx", 200), ("fy", 200), ("cx", 79.5), ("cy", 59.5)):
                by_id(browser, name).clear()
                by_id(browser, name).send_keys(str(value))
        by_id(browser, "detect").click()
        rid = wait_for_new_request(browser, before, f"{path.name}'s grasps")
        assert not by_id(browser, "banner").is_displayed(), by_id(browser, "banner").text
        entry = httpx.get(f"{ui_server.url}/requests/recent/{rid}", headers=auth()).json()
        assert entry["options"]["clouds"] == 1
        assert entry["counts"]["points_in"] == (
            len(pts) if path.suffix == ".ply" else h * w - 2 * w
        )  # valid pixels
        assert int(by_id(browser, "view").get_attribute("data-grippers")) == len(entry["grasps"])
    assert severe(browser) == []


def test_a_wrong_api_key_shows_a_clear_message(ui_server, browser):
    open_page(browser, ui_server, key=None)
    banner = by_id(browser, "banner")
    assert "needs an API key" in banner.text and banner.get_attribute("data-kind") == "info"
    by_id(browser, "key-input").send_keys(WRONG_KEY)
    by_id(browser, "key-submit").click()
    wait(browser, lambda d: "refused" in by_id(d, "banner").text, what="the refusal")
    assert by_id(browser, "banner").get_attribute("data-kind") == "error"
    assert (
        "API key" in by_id(browser, "banner").text and "MULTIGRASP_API_KEY" in by_id(browser, "banner").text
    )
    assert by_id(browser, "key-input").is_displayed()
    assert by_id(browser, "example").get_attribute("disabled") is not None
    # only the refused request itself is in the console: no script error, nothing broken
    errors = severe(browser)
    assert errors and all("401" in e["message"] for e in errors), errors
    by_id(browser, "key-input").send_keys(KEY)  # and the right key still works on the same page
    by_id(browser, "key-submit").click()
    wait(
        browser,
        lambda d: d.find_element("tag name", "body").get_attribute("data-ready") == "true",
        what="the page to connect with the right key",
    )
    assert not by_id(browser, "banner").is_displayed()


def test_clicking_held_stores_an_outcome_readable_through_the_api(ui_server, browser):
    open_page(browser, ui_server)
    rid = show_example(browser, top_k=5)
    entry = httpx.get(f"{ui_server.url}/requests/recent/{rid}", headers=auth()).json()
    assert entry["outcome_id"]
    grasp = entry["grasps"][1]
    click(browser, f'#grasps tbody tr[data-grasp-id="{grasp["id"]}"]')
    wait(browser, lambda d: by_id(d, "outcome-buttons").is_displayed(), what="the outcome buttons")
    click(browser, '#outcome-buttons button[data-outcome="held"]')
    wait(
        browser,
        lambda d: by_id(d, "outcome-status").get_attribute("data-result") == "recorded",
        what="the outcome to be recorded",
    )
    served = httpx.get(f"{ui_server.url}/grasps/{entry['outcome_id']}/outcomes", headers=auth()).json()
    by_id_ = {g["grasp_id"]: g for g in served["grasps"]}
    assert by_id_[grasp["id"]]["type"] == grasp["type"]
    assert (
        by_id_[grasp["id"]]["outcome"]["success"] is True and by_id_[grasp["id"]]["outcome"]["cause"] is None
    )
    assert all(g["outcome"] is None for i, g in by_id_.items() if i != grasp["id"])  # only the clicked one
    # the success-rate panel shows it (from GET /outcomes/summary)
    wait(
        browser,
        lambda d: any(grasp["type"] in r.text and "1/1" in r.text for r in css(d, "#rates tbody tr")),
        timeout=10,
        what="the success rate of the type",
    )
    assert severe(browser) == []


# ------------------------------------------------------------------------------ JSON endpoints
def test_gripper_endpoint_is_the_spec_the_filters_use(ui_server):
    from multigrasp.gripper import load_gripper

    assert httpx.get(f"{ui_server.url}/gripper").status_code == 401
    body = httpx.get(f"{ui_server.url}/gripper", headers=auth()).json()
    spec = load_gripper()  # the default hand, which the service loads unless told otherwise
    assert body["hash"] == spec.hash and body["pregrasp_distance"] == spec.pregrasp_distance
    assert [t["name"] for t in body["types"]] == spec.type_names
    for t in spec.grasp_types:
        got = body["types"][t.index]
        boxes = spec.collision_boxes(t.index)
        assert (got["mode"], got["grip"], got["palm_offset"]) == (t.mode, t.grip, t.palm_offset)
        np.testing.assert_array_equal(got["collision_boxes"]["centers"], boxes.centers)
        np.testing.assert_array_equal(got["collision_boxes"]["rotations"], boxes.rotations)
        np.testing.assert_array_equal(got["collision_boxes"]["half_extents"], boxes.half_extents)


def _metric_samples(text: str) -> list:
    return [s for f in text_string_to_metric_families(text) for s in f.samples]


def test_stats_reports_the_numbers_of_metrics(ui_server, scene):
    from multigrasp_client import GraspClient

    with GraspClient(ui_server.url, api_key=KEY) as client:
        client.detect(scene["clouds"], scene["poses"], top_k=3)
    httpx.post(f"{ui_server.url}/grasps", headers=auth() | {"Content-Type": "application/json"}, content=b"{")
    stats = httpx.get(f"{ui_server.url}/stats", headers=auth()).json()
    metrics = httpx.get(f"{ui_server.url}/metrics", headers=auth()).text
    classes: dict[str, float] = {}
    for s in _metric_samples(metrics):
        if s.name == "multigrasp_http_requests_total" and s.labels["route"] == "/grasps":
            key = s.labels["status"][0] + "xx"
            classes[key] = classes.get(key, 0.0) + s.value
        if s.name == "multigrasp_queue_depth":
            assert stats["queue_depth"] == s.value
        if s.name == "multigrasp_model_info" and s.value == 1:
            assert (
                stats["model"]["name"] == s.labels["name"]
                and stats["model"]["version"] == s.labels["version"]
            )
        if s.name == "multigrasp_http_request_duration_seconds_count" and s.labels["route"] == "/grasps":
            assert 0 < stats["grasps"]["latency_ms"]["count"] <= s.value  # over the window (or all of it)
    assert classes["4xx"] >= 1 and classes["2xx"] >= 1
    assert {k: v for k, v in stats["grasps"]["by_class"].items() if v} == {
        k: v for k, v in classes.items() if v
    }
    lat = stats["grasps"]["latency_ms"]
    assert 0 < lat["p50"] <= lat["p95"]
    assert stats["outcomes_enabled"] is True
    assert httpx.get(f"{ui_server.url}/stats").status_code == 401  # guarded like /metrics


def test_histogram_quantile_matches_promql():
    from multigrasp.service.ui.stats import histogram_quantile

    buckets = {0.1: 5.0, 0.2: 10.0, 0.5: 10.0, float("inf"): 10.0}
    assert histogram_quantile(0.5, buckets) == pytest.approx(0.1)
    assert histogram_quantile(0.75, buckets) == pytest.approx(0.15)
    assert histogram_quantile(0.5, {0.1: 0.0, float("inf"): 0.0}) is None
    assert histogram_quantile(0.99, {0.1: 1.0, float("inf"): 3.0}) == pytest.approx(
        0.1
    )  # +Inf: highest bound
    # against numpy on samples: the estimate lies in the bucket that holds the true quantile
    rng = np.random.default_rng(1)
    samples = rng.lognormal(-2.0, 0.6, 5000)
    les = [0.025, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5, 1.0, float("inf")]
    cumulative = {le: float((samples <= le).sum()) for le in les}
    for q in (0.5, 0.95):
        true = float(np.quantile(samples, q))
        hi = next(le for le in les if le >= true)
        lo = max([0.0] + [le for le in les if le < hi])
        assert lo <= histogram_quantile(q, cumulative) <= hi


def test_recent_requests_are_bounded_and_newest_first(ui_server, scene):
    from multigrasp_client import GraspClient

    ids = []
    with GraspClient(ui_server.url, api_key=KEY) as client:
        for seed in range(RECENT + 1):
            ids.append(
                client.detect(
                    scene["clouds"], scene["poses"], top_k=2, num_candidates=60, seed=seed
                ).request_id
            )
    assert httpx.get(f"{ui_server.url}/requests/recent").status_code == 401
    body = httpx.get(f"{ui_server.url}/requests/recent", headers=auth()).json()
    assert body["capacity"] == RECENT and body["max_points"] == RECENT_POINTS
    assert [r["request_id"] for r in body["requests"]] == ids[::-1][:RECENT]
    first = body["requests"][0]
    assert {"counts", "timings_ms", "grasps", "outcome_id"} <= set(first)
    assert first["timings_ms"]["decode"] > 0 and first["counts"]["generated"] > 0
    assert all(r["cloud"]["points"] <= RECENT_POINTS for r in body["requests"])
    gone = httpx.get(f"{ui_server.url}/requests/recent/{ids[0]}", headers=auth())
    assert gone.status_code == 404 and "MULTIGRASP_UI_RECENT" in gone.json()["error"]["message"]
    one = httpx.get(f"{ui_server.url}/requests/recent/{ids[-1]}", headers=auth()).json()
    pts = np.frombuffer(base64.b64decode(one["cloud"]["points_b64"]), "<f4").reshape(-1, 3)
    assert len(pts) == one["cloud"]["points"] and np.isfinite(pts).all()


def test_the_page_can_be_turned_off(model_path, tmp_path):
    srv = start_server(
        model_path, tmp_path, env={"MULTIGRASP_UI": "false", "MULTIGRASP_WARMUP": "false"}, wait=False
    )
    try:
        deadline = time.monotonic() + 60
        while True:
            try:
                if httpx.get(f"{srv.url}/healthz", timeout=2).status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            assert time.monotonic() < deadline, "the server did not start"
            time.sleep(0.2)
        for path in ("/ui/", "/ui/static/app.js", "/requests/recent", "/ui/config"):
            assert httpx.get(f"{srv.url}{path}").status_code == 404, path
        assert httpx.get(f"{srv.url}/gripper").status_code == 200  # part of the API, not of the page
    finally:
        srv.stop()


def test_the_page_is_served_from_the_package_with_its_vendor_bundle(ui_server):
    page = httpx.get(f"{ui_server.url}/ui", follow_redirects=True)
    assert page.status_code == 200 and "text/html" in page.headers["content-type"]
    assert "default-src 'self'" in page.headers["content-security-policy"]
    assert "http" not in page.text.split("<body>")[0].replace('href="data:,"', "")  # no CDN, no other origin
    vendor = httpx.get(f"{ui_server.url}/ui/static/vendor/vendor.js")
    assert vendor.status_code == 200 and "OrbitControls" in vendor.text and "WebGLRenderer" in vendor.text
    assert httpx.get(f"{ui_server.url}/ui/example-scene.npz").status_code == 401
