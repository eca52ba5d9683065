"""`curvebridge learn` / `predict` against scikit-learn on the committed synthetic fixture
(crates/learn/tests/fixtures/study_like_400.csv: 400 rows, 22 features, 5 levels), and on
the committed campaigns' learning outputs (docs/results/learn, docs/results/design/learn):
the SVM's test accuracies per task and k, and the regressor of ln(evaluation value)
against scikit-learn's `GradientBoostingRegressor`.

Reference: for every task and k, scikit-learn's
`OneVsRestClassifier(SVC(kernel="rbf", C=C, gamma=gamma, tol=1e-3))` trained on the same
split (splits.csv), the same top-k features (tasks.csv) standardised by `StandardScaler`
on the training set, with the C and gamma chosen by curvebridge's cross-validation.
Tolerance: every test accuracy within 2 percentage points (both solve the same dual to
tol 1e-3; the predictions may differ only where two decision values nearly tie). Where
scikit-learn's own top two decision values tie within 5e-3 on a share s of the test
samples, the allowance is 2 pp + s (with k = 1 only the speed is known, every test sample
of a held-out speed is the same point, and the classes that see no positive there all
score -1 to solver precision).
"""

import csv
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from sklearn.ensemble import GradientBoostingRegressor
from sklearn.linear_model import LinearRegression
from sklearn.multiclass import OneVsRestClassifier
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import FunctionTransformer, StandardScaler
from sklearn.svm import SVC

ROOT = Path(__file__).resolve().parents[2]
BIN = os.environ.get("CURVEBRIDGE_BIN", str(ROOT / "target" / "release" / "curvebridge"))
FIXTURE = ROOT / "crates" / "learn" / "tests" / "fixtures" / "study_like_400.csv"
CAMPAIGNS = [ROOT / "docs" / "results", ROOT / "docs" / "results" / "design"]
# A 3 x 3 grid keeps the test to a few seconds; the default 5 x 5 grid runs in the bench.
GRID = ["--c-grid", "1,10,100", "--gamma-grid", "0.01,0.1,1"]


def run(*args, check=True):
    return subprocess.run([BIN, *args], capture_output=True, text=True, check=check)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def learned(tmp_path_factory):
    out = tmp_path_factory.mktemp("learn")
    r = run("learn", "--dataset", str(FIXTURE), "--out", str(out), "--json", *GRID)
    return out, json.loads(r.stdout)


def undetermined_share(z, y, zt, c, gamma, predicted):
    """Share of the test samples whose scikit-learn label at the stopping tolerance both
    solvers use (1e-3, libsvm's eps) differs from its label solved to 1e-8: labels that the
    tolerance leaves undetermined, so two correct solvers stopping at 1e-3 may give either
    (measured on the default campaign's task 4, k = 2, C = 1000, γ = 1: 3 of 80 test labels
    move between 1e-3 and 1e-8 in scikit-learn, and 2 in curvebridge's solver, whose
    accuracy at 1e-8 is then within one sample of scikit-learn's)."""
    tight = OneVsRestClassifier(SVC(kernel="rbf", C=c, gamma=gamma, tol=1e-8)).fit(z, y)
    return float(np.mean(tight.predict(zt) != predicted))


def check_against_scikit_learn(data, tasks_rows, splits):
    """Every task and k of tasks.csv refitted by scikit-learn on the same split, features
    and C, gamma; returns (differences without ties, [(task, k, tied share)], worst).
    A sample is tied when scikit-learn's two best decision values are within 5e-3; where a
    difference exceeds 2 pp + that share, the share of labels the stopping tolerance leaves
    undetermined (`undetermined_share`) is counted as tied instead, when larger."""
    assert len(splits) == len(data)
    y = np.array([int(r["level"]) for r in data])
    worst = 0.0
    diffs = []
    ties = []
    for row in tasks_rows:
        t = row["task"]
        feats = row["features"].split(";")
        x = np.array([[float(r[f]) for f in feats] for r in data])
        train = np.array([s[f"task_{t}"] == "train" for s in splits])
        scaler = StandardScaler().fit(x[train])
        clf = OneVsRestClassifier(SVC(kernel="rbf", C=float(row["c"]), gamma=float(row["gamma"]), tol=1e-3))
        clf.fit(scaler.transform(x[train]), y[train])
        zt = scaler.transform(x[~train])
        predicted = clf.predict(zt)
        acc = float(np.mean(predicted == y[~train]))
        top2 = np.sort(clf.decision_function(zt), axis=1)[:, -2:]
        tied = float(np.mean(top2[:, 1] - top2[:, 0] < 5e-3))
        diff = abs(acc - float(row["test_accuracy"]))
        if diff > 0.02 + tied + 1e-9:
            z = scaler.transform(x[train])
            tied = max(tied, undetermined_share(z, y[train], zt, float(row["c"]), float(row["gamma"]), predicted))
        if tied > 0:
            ties.append((int(t), int(row["k"]), round(tied, 3)))
        else:
            diffs.append(diff)
            worst = max(worst, diff)
        assert diff <= 0.02 + tied + 1e-9, (
            f"task {t}, k = {row['k']}: curvebridge {row['test_accuracy']}, sklearn {acc:.4f}, tied {tied}")
    return diffs, ties, worst


def test_accuracies_match_scikit_learn(learned):
    out, summary = learned
    data = read_csv(FIXTURE)
    assert len(data) == 400
    diffs, ties, worst = check_against_scikit_learn(data, read_csv(out / "tasks.csv"), read_csv(out / "splits.csv"))
    assert len(diffs) + len(ties) == 6 * 22
    assert len(diffs) >= 100, f"too many cases with ties: {ties}"
    print(f"{len(diffs)} cases without ties; with ties (task, k, tied share) {ties}; max |accuracy difference| = "
          f"{100 * worst:.2f} pp, mean = {100 * np.mean(diffs):.3f} pp")
    assert [t["task"] for t in summary["tasks"]] == [1, 2, 3, 4, 5, 6]


def committed(campaign):
    learn = campaign / "learn"
    if not (learn / "tasks.csv").exists() or not (campaign / "dataset.csv").exists():
        pytest.skip(f"{campaign} has no committed learning outputs")
    return learn


@pytest.mark.parametrize("campaign", CAMPAIGNS, ids=["default", "design"])
def test_committed_campaign_accuracies_match_scikit_learn(campaign):
    # The same check as on the fixture, on the committed campaign's own tasks.csv and
    # splits.csv (the 5 x 5 grid's chosen C, gamma per task and k).
    learn = committed(campaign)
    data = read_csv(campaign / "dataset.csv")
    diffs, ties, worst = check_against_scikit_learn(data, read_csv(learn / "tasks.csv"), read_csv(learn / "splits.csv"))
    assert len(diffs) + len(ties) == 6 * 22
    print(f"{campaign.name}: {len(diffs)} cases without ties, {sum(d == 0 for d in diffs)} identical; "
          f"ties {ties}; max |difference| {100 * worst:.2f} pp")


def tree_predictions(reg, x):
    """The model file's boosted regressor evaluated in NumPy (breadth-first complete
    trees: x > threshold goes right)."""
    depth = reg["depth"]
    internal = 2 ** depth - 1
    feat = np.array(reg["feature"]).reshape(-1, internal)
    thr = np.array(reg["threshold"]).reshape(-1, internal)
    leaf = np.array(reg["leaf"]).reshape(-1, 2 ** depth)
    f = np.full(len(x), reg["base"])
    if reg.get("trend"):
        j, b = reg["trend"]
        f += b * np.log(x[:, int(j)])
    rows = np.arange(len(x))
    for t in range(len(leaf)):
        node = np.zeros(len(x), dtype=int)
        for _ in range(depth):
            right = x[rows, feat[t, node]] > thr[t, node]
            node = 2 * node + 1 + right
        f += leaf[t, node - internal]
    return f


@pytest.mark.parametrize("campaign", CAMPAIGNS, ids=["default", "design"])
def test_committed_regressor_matches_scikit_learn_gradient_boosting(campaign):
    # Reference: scikit-learn's GradientBoostingRegressor (squared error, same number of
    # trees, depth, learning rate, min_samples_leaf = 1, no subsampling; for the ln-speed
    # trend a LinearRegression on ln(speed) as `init`) fitted on the same 400 rows. Both
    # grow the same least-squares trees: the first 200 trees (all, if fewer) must agree on
    # every row to 1e-6 of ln r, and the whole ensembles within 0.05, their in-sample RMSE
    # within 0.005. Measured: the campaign before the seed fix agrees on all 400 trees
    # (max 9.0e-8, the float32 rounding of scikit-learn's inputs); the design-level campaign
    # on the first 400 of its 800 (2.7e-8), then one split differs and the full ensembles
    # differ by 1.8e-3 (median), 1.6e-2 (max), in-sample RMSE 0.0108 against 0.0104.
    learn = committed(campaign)
    model = json.loads((learn / "model.json").read_text())
    reg = model.get("regression")
    if reg is None or reg["value"]["family"] != "boosting":
        pytest.skip("no boosted regressor in the model file")
    data = read_csv(campaign / "dataset.csv")
    x = np.array([[float(r[f]) for f in reg["features"]] for r in data])
    y = np.log(np.array([float(r["max_ratio"]) for r in data]))
    ours = tree_predictions(reg["value"], x)
    spec = reg["spec"]
    if spec.get("trend") is not None:
        j = int(spec["trend"])
        init = make_pipeline(FunctionTransformer(lambda a: np.log(a[:, [j]])), LinearRegression())
    else:
        init = None
    gbr = GradientBoostingRegressor(loss="squared_error", learning_rate=spec["learning_rate"],
                                    n_estimators=spec["trees"], max_depth=spec["depth"],
                                    subsample=1.0, min_samples_leaf=1,
                                    init=init, random_state=0)
    gbr.fit(x, y)
    # Staged: the first m trees of both, for m = 1 … n. They agree to float32 rounding
    # until a tree where the two pick different splits (a near-tie among the 22 features'
    # candidates, or two values scikit-learn's float32 inputs do not tell apart), from which
    # on the ensembles follow different paths to about the same fit.
    value = reg["value"]
    internal, leaves = 2 ** value["depth"] - 1, 2 ** value["depth"]
    agree_until, diverged = 0, False
    for m, theirs in enumerate(gbr.staged_predict(x), start=1):
        if m not in (1, 2, 5, 10, 20, 50, 100, 200, 300, 400, 500, 600, 700, 800) and m != spec["trees"]:
            continue
        part = dict(value, feature=value["feature"][:m * internal], threshold=value["threshold"][:m * internal],
                    leaf=value["leaf"][:m * leaves])
        d = np.abs(tree_predictions(part, x) - theirs)
        if not diverged and d.max() < 1e-6:
            agree_until = m
        else:
            diverged = True
    ours = tree_predictions(value, x)
    theirs = gbr.predict(x)
    d = np.abs(ours - theirs)
    print(f"{campaign.name}: {spec}: identical (1e-6) for the first {agree_until} trees; all {spec['trees']}: "
          f"median |difference| {np.median(d):.2e}, max {d.max():.2e}; in-sample RMSE ours "
          f"{np.sqrt(np.mean((ours - y) ** 2)):.4f}, scikit-learn {np.sqrt(np.mean((theirs - y) ** 2)):.4f}")
    assert agree_until >= min(200, spec["trees"])
    assert d.max() < 0.05 and abs(np.sqrt(np.mean((ours - y) ** 2)) - np.sqrt(np.mean((theirs - y) ** 2))) < 0.005


def test_predict_reproduces_the_model_on_its_training_rows(learned, tmp_path):
    out, summary = learned
    model = json.loads((out / "model.json").read_text())
    assert model["schema"] == "curvebridge-learn-model" and model["schema_version"] == 2
    r = run("predict", "--model", str(out / "model.json"), "--features", str(FIXTURE), "--json")
    pred = json.loads(r.stdout)
    assert len(pred["predictions"]) == 400
    assert pred["time_per_prediction_us"] < 1000
    # The same model evaluated by scikit-learn's kernel formula from the file's numbers.
    data = read_csv(FIXTURE)
    x = np.array([[float(r[f]) for f in model["features"]] for r in data])
    z = (x - np.array(model["scaler"]["mean"])) / np.array(model["scaler"]["std"])
    sv = np.array(model["svm"]["support_vectors"])
    k = np.exp(-model["svm"]["gamma"] * ((z[:, None, :] - sv[None, :, :]) ** 2).sum(-1))
    f = k @ np.array(model["svm"]["dual_coef"]).T - np.array(model["svm"]["rho"])
    levels = np.array(model["svm"]["classes"])[np.argmax(f, axis=1)]
    assert [p["level"] for p in pred["predictions"]] == levels.tolist()


def test_errors_name_the_file_and_field(tmp_path, learned):
    out, _ = learned
    bad = tmp_path / "bad.csv"
    bad.write_text(FIXTURE.read_text().replace("span_m", "span", 1))
    r = run("learn", "--dataset", str(bad), "--out", str(tmp_path / "o"), check=False)
    assert r.returncode != 0 and "bad.csv: missing column `span_m`" in r.stderr
    m = json.loads((out / "model.json").read_text())
    m["schema_version"] = 99
    (tmp_path / "m.json").write_text(json.dumps(m))
    r = run("predict", "--model", str(tmp_path / "m.json"), "--features", str(FIXTURE), check=False)
    assert r.returncode != 0 and "schema version 99" in r.stderr
    r = run("predict", "--model", str(out / "model.json"), check=False)
    assert r.returncode != 0 and r.stderr.startswith("error: ")
