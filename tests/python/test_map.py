"""foresight.load / compile and Map against the CLI's export and info."""
import os
import shutil

import numpy as np
import pytest

import foresight
from conftest import strip_timing


@pytest.fixture(scope="module")
def export(find1, cli, work):
    cli("export", find1.path, "--format", "json", "-o", work / "export.json", "-q")
    import json
    return json.loads((work / "export.json").read_text())


def test_compile_and_load_give_the_same_map(find1):
    again = foresight.load(find1.path)
    assert again.node_count == find1.node_count
    assert np.array_equal(again.nodes, find1.nodes)
    assert "272 nodes" in repr(find1)


def test_nodes_edges_and_destinations_match_the_export(find1, export):
    assert find1.node_count == len(export["nodes"])
    assert find1.nodes.shape == (find1.node_count, 2) and find1.nodes.dtype == np.float64
    assert np.allclose(find1.nodes, [[n["x"], n["y"]] for n in export["nodes"]])
    assert find1.edges.shape == (len(export["edges"]), 2)
    assert find1.edges.tolist() == [[e["u"], e["v"]] for e in export["edges"]]
    assert find1.destinations == [(d["name"], d["node"]) for d in export["destinations"]]


def test_visible_and_fov_sets_match_the_export(find1, export):
    for k in range(find1.node_count):
        assert find1.visible_nodes(k) == export["visibility"][str(k)]
        assert find1.fov_nodes(k) == [e["nodes"] for e in export["fov"] if e["from"] == k]
    with pytest.raises(IndexError):
        find1.visible_nodes(find1.node_count)
    with pytest.raises(IndexError):
        find1.fov_nodes(-1)


def test_robot_distances_are_shortest_paths_over_robot_edges(find1, export):
    import heapq
    adjacent = {k: [] for k in range(find1.node_count)}
    for e in export["edges"]:
        if e["robot"]:
            adjacent[e["u"]].append((e["v"], e["length_m"]))
            adjacent[e["v"]].append((e["u"], e["length_m"]))
    for k in (0, find1.node_count // 2, find1.node_count - 1):
        dijkstra = [float("inf")] * find1.node_count
        dijkstra[k] = 0.0
        heap = [(0.0, k)]
        while heap:
            d, u = heapq.heappop(heap)
            if d > dijkstra[u]:
                continue
            for v, w in adjacent[u]:
                if d + w < dijkstra[v]:
                    dijkstra[v] = d + w
                    heapq.heappush(heap, (d + w, v))
        row = find1.robot_distances_from(k)
        assert row.shape == (find1.node_count,) and row[k] == 0.0
        assert np.allclose(row, dijkstra, rtol=1e-5, atol=1e-4)  # the tables hold float32
    with pytest.raises(IndexError):
        find1.robot_distances_from(find1.node_count)


def test_node_at(find1):
    name, node = find1.destinations[0]
    x, y = find1.nodes[node]
    assert isinstance(find1.node_at(x, y), int)
    assert find1.node_at(-1e6, -1e6) is None


def test_graph_quality_and_info_are_the_cli_s(find1, cli):
    info = cli("info", find1.path, "--json")
    assert find1.graph_quality == info["graph_quality"]
    assert strip_timing(find1.info()) == strip_timing({k: v for k, v in info.items() if k != "load"})
    assert find1.robot["speed_mps"] > 0 and find1.step_seconds > 0


def test_bad_files_are_input_errors(source_dir, work, find1):
    with pytest.raises(foresight.InputError, match="nope.fsm"):
        foresight.load(str(work / "nope.fsm"))
    truncated = work / "truncated.fsm"
    truncated.write_bytes(open(find1.path, "rb").read()[:1000])
    with pytest.raises(foresight.InputError, match="truncated.fsm"):
        foresight.load(str(truncated))
    with pytest.raises(foresight.InputError, match="resolution"):
        foresight.compile(os.path.join(source_dir, "tests/fixtures/maps/broken/no_resolution.yaml"),
                          str(work / "bad.fsm"))
    assert not (work / "bad.fsm").exists(), "no partial output"
    assert issubclass(foresight.InputError, ValueError)


def test_compile_takes_the_cli_s_options(source_dir, work):
    m = foresight.compile(os.path.join(source_dir, "data/known_a/scenario.yaml"), str(work / "known_a.fsm"),
                          distance_tables="on-demand", threads=2)
    assert m.info()["distance_tables"] == "on-demand"
    with pytest.raises(foresight.InputError, match="distance-tables"):
        foresight.compile(os.path.join(source_dir, "data/known_a/scenario.yaml"), str(work / "x.fsm"),
                          distance_tables="sometimes")
