"""The module and the `invoc` command give the same numbers on the examples.

Both run the same pipeline/ calls on the same inputs, so the numbers agree to round-off: the
forward solve repeats to ~6e-12 relative from run to run (tests/pipeline/sweep_test), hence the
1e-9 relative tolerance; iteration counts and statuses agree exactly.
"""

import json

import numpy as np
import pytest

import invoc

REL = 1e-9


def weights_of(result):
    return dict(zip(result.terms, result.weights.tolist()))


@pytest.mark.parametrize("name", ["planar-reach.yaml", "reach-minjerk.yaml"])
def test_solve_matches_cli(cli_result, examples, name):
    cli = cli_result("solve", examples / name)
    r = invoc.solve(examples / name)
    assert r.status == cli["status"] == "solved"
    assert r.iterations == cli["iterations"]
    assert r.objective == pytest.approx(cli["objective"], rel=REL)
    assert weights_of(r) == pytest.approx(cli["weights"], rel=REL)
    # The violation at the solution is a residual of round-off size (~1e-9 m here, below Ipopt's
    # tol): its digits are round-off, so it is compared absolutely, at 1e-12.
    assert r.report["constraint_violation"] == pytest.approx(cli["constraint_violation"], rel=0,
                                                             abs=1e-12)


def test_identify_matches_cli(cli_result, examples):
    f = examples / "identify-planar.yaml"
    cli = cli_result("identify", f)
    r = invoc.identify(f)
    assert r.status == cli["status"] == "solved"
    assert r.converged
    assert r.iterations == cli["iterations"]
    assert weights_of(r) == pytest.approx(cli["weights"], rel=REL)
    assert r.rmsd_mm == pytest.approx(cli["rmsd_mm"], rel=1e-6, abs=1e-12)
    assert r.objective == pytest.approx(cli["objective"], rel=1e-6, abs=1e-15)
    # The file's comment: the weights come back to ~1e-5 from a solve with 0.5, 0.3, 0.2.
    assert r.weights == pytest.approx([0.5, 0.3, 0.2], abs=1e-4)


def test_identify_write_matches_cli_files(cli_result, examples, tmp_path):
    f = examples / "identify-planar.yaml"
    cli = cli_result("identify", f)
    r = invoc.identify(f)
    r.write(tmp_path)
    files = sorted(p.name for p in tmp_path.iterdir())
    assert files == cli_result.files("identify", f)
    assert {"paths.svg", "result.json", "single_terms.svg", "trajectory.csv"} <= set(files)
    mine = json.loads((tmp_path / "result.json").read_text())
    assert mine["command"] == cli["command"]
    assert mine["weights"] == pytest.approx(cli["weights"], rel=REL)
    assert set(mine) == set(cli)
    # trajectory.csv: one row per node, the identified motion.
    rows = np.loadtxt(tmp_path / "trajectory.csv", delimiter=",", skiprows=1)
    assert rows.shape[0] == len(r.motion)
    np.testing.assert_allclose(rows[:, 0], r.motion.time, rtol=0, atol=1e-15)


def test_sweep_matches_cli(cli_result, examples, tmp_path):
    f = examples / "identify-planar.yaml"
    cli = cli_result("sweep", f, "--inits", 3, "--init", "vertices", "--jobs", 1)
    r = invoc.sweep(f, inits=3, init="vertices", workers=1)
    assert r.status == cli["status"]
    assert r.total == r.done == cli["runs"] == 3
    assert r.succeeded == cli["succeeded"]
    assert len(r.solutions) == len(cli["solutions"])
    assert dict(zip(r.terms, r.solutions[0]["weights"].tolist())) == pytest.approx(cli["weights"],
                                                                                  rel=REL)
    # The vertices are the starts: e_1, e_2, e_3.
    np.testing.assert_array_equal(r.initial_weights, np.eye(3))
    r.write(tmp_path)
    files = sorted(p.name for p in tmp_path.iterdir())
    assert files == cli_result.files("sweep", f, "--inits", 3, "--init", "vertices", "--jobs", 1)
    assert {"result.json", "results.jsonl", "weights.svg"} <= set(files)
    # The journal: a header line, then one record per run with the run's weights.
    records = [json.loads(line) for line in (tmp_path / "results.jsonl").read_text().splitlines()]
    runs = [rec for rec in records if "run" in rec]
    assert [rec["run"] for rec in runs] == [0, 1, 2]
    np.testing.assert_array_equal([rec["final_weights"] for rec in runs], r.final_weights)


def test_sparsity_matches_cli(cli_result, examples):
    f = examples / "identify-planar.yaml"
    cli = cli_result("sparsity", f)
    r = invoc.sparsity(f)
    assert len(r.cases) == len(cli["cases"]) == 1
    mine, theirs = r.cases[0], cli["cases"][0]
    assert mine["intervals"] == theirs["intervals"] == 50
    for problem in ("forward", "kkt"):
        for key in ("variables", "constraints", "jacobian_nnz", "hessian_nnz"):
            assert mine[problem][key] == theirs[problem][key], (problem, key)


def test_transfer_matches_cli(cli_result, examples, tmp_path):
    f = examples / "transfer-icub.yaml"
    cli = cli_result("transfer", f)
    r = invoc.transfer(f)
    assert r.status == cli["status"]
    assert r.iterations == cli["iterations_total"]
    assert r.duration == pytest.approx(cli["duration"], rel=REL)
    assert r.report["objective"] == pytest.approx(cli["objective"], rel=REL)
    assert weights_of(r) == pytest.approx(cli["weights"], rel=REL)
    assert r.rounds == 1 and r.duration_mode == cli["duration_mode"]
    assert r.binding_limit["kind"] == cli["binding_limit"]["kind"]
    assert r.binding_limit["ratio"] == pytest.approx(cli["binding_limit"]["ratio"], rel=REL)
    # Reference samples at the controller rate (its file name says the rate, in Hz).
    rate = int(next(n for n in cli_result.files("transfer", f) if n.startswith("reference_"))
               .removeprefix("reference_").removesuffix("hz.csv"))
    assert r.reference["dt"] == pytest.approx(1.0 / rate)
    assert r.reference["q"].shape == (len(r.reference["time"]), len(r.joint_names))
    r.write(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == cli_result.files("transfer", f)


def test_kitchen_pipeline_matches_cli(cli_result, examples, tmp_path):
    f = examples / "kitchen-pipeline.yaml"
    cli = cli_result("pipeline", f)
    r = invoc.kitchen_pipeline(f)
    assert r.status == cli["status"]
    assert r.k == cli["k"] == len(r.clusters)
    for mine, theirs in zip(r.clusters, cli["clusters"]):
        assert mine["status"] == theirs["status"]
        assert mine["members"] == theirs["members"]
        assert dict(zip(r.terms, mine["weights"].tolist())) == pytest.approx(theirs["weights"],
                                                                            rel=REL)
        assert mine["rmsd_mm"] == pytest.approx(theirs["rmsd_mm"], rel=REL)
    assert r.weights.shape == (r.k, len(r.terms))
    r.write(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == cli_result.files("pipeline", f)
    for c in range(r.k):  # each cluster's identify files, as the command writes them
        assert sorted(p.name for p in (tmp_path / f"cluster_{c}").iterdir()) == sorted(
            p.name for p in (cli_result.folder("pipeline", f) / f"cluster_{c}").iterdir())


def test_cluster_matches_cli(cli_result, examples, tmp_path):
    f = examples.parent / "data" / "synthetic-kitchen" / "cluster.yaml"
    cli = cli_result("cluster", f)
    r = invoc.cluster(f)
    assert r.k == cli["k"] and r.sizes == cli["sizes"]
    assert r.silhouette == pytest.approx(cli["silhouette"], rel=REL)
    r.write(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == cli_result.files("cluster", f)
    # The assignment and the DTW matrix, as the command wrote them (%.17g: every digit).
    for name in ("clusters.csv", "distances.csv"):
        assert (tmp_path / name).read_text() == (cli_result.folder("cluster", f) / name).read_text()


def test_synthesize_matches_cli(cli_result, examples, tmp_path):
    f = examples.parent / "data" / "synthetic-kitchen" / "synth.yaml"
    cli_folder = cli_result.folder("synth", f)
    r = invoc.synthesize(f)
    assert r.status == "solved"
    assert r.poses.shape == (len(r.time), len(r.joints), 3)
    r.write(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == cli_result.files("synth", f)
    assert (tmp_path / "labels.csv").read_text() == (cli_folder / "labels.csv").read_text()
    mine = np.genfromtxt(tmp_path / "poses.csv", delimiter=",", skip_header=1)
    theirs = np.genfromtxt(cli_folder / "poses.csv", delimiter=",", skip_header=1)
    # poses.csv has 0.01 mm: a round-off difference can move the last digit by one, no more.
    np.testing.assert_allclose(mine, theirs, rtol=0, atol=0.0100001)
