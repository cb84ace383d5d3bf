"""``make up`` of a subset of the mesh, against a given router or configuration file."""

import sys

import pytest

from services.mesh.__main__ import chosen, main
from services.mesh.processes import mesh_processes, with_config_file
from shared.graph import load_graph

SERVICES = [n.id for n in load_graph().launched]


def test_only_picks_the_router_and_services_named():
    assert chosen(None, SERVICES) == (True, SERVICES)
    assert chosen("router,parser reasoner", SERVICES) == (True, ["parser", "reasoner"])
    assert chosen(" planner  recorder ", SERVICES) == (False, ["planner", "recorder"])
    with pytest.raises(ValueError, match="unknown bogus"):
        chosen("router bogus", SERVICES)
    with pytest.raises(ValueError, match="nothing given"):
        chosen(" , ", SERVICES)


def test_with_config_file_drops_the_endpoint_flag_and_names_the_file(tmp_path):
    command = ["py", "-m", "x", "--router", "tcp/127.0.0.1:1", "--world", "w.yaml"]
    out = with_config_file(command, "--router", str(tmp_path / "c.json5"))
    assert out == [
        "py",
        "-m",
        "x",
        "--world",
        "w.yaml",
        "--zenoh-config",
        str(tmp_path / "c.json5"),
    ]


def test_mesh_processes_with_configuration_files():
    values = {
        "router": "tcp/127.0.0.1:9",
        "world": "w",
        "homes": "",
        "scenario": "",
        "recordings": "r",
        "robots": "",
    }
    router, nodes = mesh_processes(
        load_graph(), zenoh_config="/c.json5", router_config="/r.json5", **values
    )
    assert router.command == (sys.executable, "-m", "services.router", "--zenoh-config", "/r.json5")
    for node in nodes:
        assert "--router" not in node.command and node.command[-2:] == (
            "--zenoh-config",
            "/c.json5",
        )
    _, plain = mesh_processes(load_graph(), **values)
    assert all("tcp/127.0.0.1:9" in n.command and "--zenoh-config" not in n.command for n in plain)


def test_up_refuses_a_bad_subset_or_file_in_one_line(capsys, tmp_path):
    assert main(["--run-dir", str(tmp_path), "up", "--only", "router bogus"]) == 2
    assert main(["--run-dir", str(tmp_path), "up", "--router-config", str(tmp_path / "no")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and "bogus" in err[0] and "cannot use" in err[1]
    assert not (tmp_path / "mesh.json").exists()  # nothing was started
