"""bench/clear_table.py's ``--gripper``: the servers it starts get the gripper through their
environment, and a trial run refuses a service whose hand is not the one it simulates (its
grasps would be planned for fingers the trials do not have)."""

from __future__ import annotations

import httpx
import pytest
from helpers.paths import load_bench_script
from multigrasp.gripper import load_gripper
from multigrasp.sim.clearing.servers import serving


@pytest.fixture(scope="module")
def clear_table():
    return load_bench_script("clear_table")


def test_serving_hands_its_environment_to_every_server(model_path, tmp_path):
    key = "g" * 32
    with serving({"5type": model_path}, tmp_path / "logs", env={"MULTIGRASP_API_KEY": key}) as urls:
        url = urls["5type"]
        assert httpx.get(f"{url}/model", timeout=30).status_code == 401
        card = httpx.get(f"{url}/model", headers={"Authorization": f"Bearer {key}"}, timeout=30)
        assert card.status_code == 200


def test_a_service_of_another_hand_than_the_simulated_one_is_refused(clear_table, server):
    served = load_gripper()  # the shared server runs the default hand
    clear_table.check_served_gripper({"5type": server.url}, served)  # the same hand: no complaint
    other = load_gripper("robotiq_3f")
    assert other.hash != served.hash
    with pytest.raises(SystemExit) as err:
        clear_table.check_served_gripper({"5type": server.url}, other)
    msg = str(err.value)
    assert served.hash in msg and other.hash in msg and "--gripper" in msg
