"""The Table 2 numbers in docs/pointbot.md and docs/reacher.md are what the committed per-seed CSVs give.

Each folder of docs/tables/<env>/ holds one study reading's per-seed tables (table2_<env>_seed_<S>.csv), the
study's aggregate of them (table2_<env>.csv) and its verdicts (claims.csv). Checked here:
- `psd aggregate` over the per-seed tables gives the aggregate's means;
- every Policy table of the docs is the aggregate of the folder named last before it (mean ± sd, 3 decimals);
- every claims table there is that folder's claims.csv (verdict, estimate and interval);
- every row of a claims × readings table is the claims.csv of its reading's folder, and every folder has a row.
"""
import csv
import pathlib
import re

import pytest

from conftest import SOURCE

ENVS = ("pointbot", "reacher")
TABLES = SOURCE / "docs" / "tables"
FOLDERS = sorted({p.parent for env in ENVS for p in (TABLES / env).rglob(f"table2_{env}_seed_*.csv")})
# a table's columns in the docs, in order, and the aggregate's columns they print
METRICS = ("pareto_min", "pareto_avg", "pareto_max", "stochastic_rate", "strict_rate", "strict_rate_standardized")
NUMBER = r"[+−-]?\d+\.\d+"


def number(text):
    return float(text.replace("−", "-"))


def env_of(folder):
    return folder.relative_to(TABLES).parts[0]


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def markdown_tables(text):
    """(position, header cells, body rows as cell lists) of every Markdown table."""
    found, lines, i = [], text.split("\n"), 0
    offsets = [0]
    for line in lines:
        offsets.append(offsets[-1] + len(line) + 1)
    while i < len(lines):
        if lines[i].startswith("|") and i + 1 < len(lines) and lines[i + 1].startswith("|---"):
            header = [c.strip() for c in lines[i].strip("|").split("|")]
            body, j = [], i + 2
            while j < len(lines) and lines[j].startswith("|"):
                body.append([c.strip() for c in lines[j].strip("|").split("|")])
                j += 1
            found.append((offsets[i], header, body))
            i = j
        else:
            i += 1
    return found


def folder_before(text, position, env):
    """The docs/tables folder named last before `position` (the headline's folder for table2_<env>_seed_<S>)."""
    best, folder = -1, None
    for m in re.finditer(rf"docs/tables/{env}/([A-Za-z0-9_.=-]+/)?", text[:position]):
        if m.start() > best:
            best = m.start()
            sub = m.group(1)
            folder = TABLES / env / sub.rstrip("/") if sub and not sub.startswith("table2_") else TABLES / env
    return folder


def test_there_are_result_folders():
    assert TABLES / "pointbot" in FOLDERS and TABLES / "reacher" in FOLDERS


@pytest.mark.parametrize("folder", FOLDERS, ids=lambda f: str(f.relative_to(TABLES)))
def test_psd_aggregate_gives_the_committed_means(folder, cli, tmp_path):
    env = env_of(folder)
    seeds = sorted(folder.glob(f"table2_{env}_seed_*.csv"))
    cli("aggregate", *seeds, "--resamples", "100", "--metrics", ",".join(METRICS), "--out", tmp_path)
    means = {(r["method"], r["metric"]): float(r["mean"]) for r in rows(tmp_path / "aggregate.csv")}
    committed = rows(folder / f"table2_{env}.csv")
    assert committed and all(int(r["seeds"]) == len(seeds) for r in committed)
    for r in committed:
        for m in METRICS:
            # both are printed to 6 decimals, the aggregate from per-seed values printed to 6 decimals
            assert means[(r["method"], m)] == pytest.approx(float(r[m]), abs=1.5e-6), (r["method"], m)


@pytest.mark.parametrize("env", ENVS)
def test_the_docs_tables_are_the_committed_ones(env):
    text = (SOURCE / "docs" / f"{env}.md").read_text()
    policy_tables = claims_tables = 0
    study_readings = set()
    for position, header, body in markdown_tables(text):
        if header[0] == "Policy":
            folder = folder_before(text, position, env)
            assert folder in FOLDERS, f"docs/{env}.md: a Policy table after no committed folder ({folder})"
            committed = {r["method"]: r for r in rows(folder / f"table2_{env}.csv")}
            assert len(body) == len(committed), folder
            for cells in body:
                r = committed[cells[0]]
                for m, cell in zip(METRICS, cells[1:]):
                    mean, sd = re.match(rf"({NUMBER}) ± ({NUMBER})", cell).groups()
                    # the CSV keeps 6 decimals of the value the Markdown rounded to 3
                    assert (number(mean), number(sd)) == pytest.approx((float(r[m]), float(r[m + "_sd"])),
                                                                       abs=5e-4 + 1e-6), (folder, cells[0], m)
            policy_tables += 1
        elif header[:2] == ["claim", "verdict"]:
            folder = folder_before(text, position, env)
            verdicts = rows(folder / "claims.csv")
            assert len(body) == len(verdicts), folder
            for cells, v in zip(body, verdicts):
                assert cells[1].strip("*") == v["verdict"], (folder, v["claim"])
                values = [number(x) for x in re.findall(NUMBER, cells[3])]
                assert values == pytest.approx([float(v["estimate"]), float(v["ci_low"]), float(v["ci_high"])],
                                               abs=5e-4 + 1e-9), (folder, v["claim"])
            claims_tables += 1
        elif header[:2] == ["reading", "seeds"]:
            for cells in body:
                reading = cells[0].strip("`")
                folder = TABLES / env / ("." if reading == "headline" else reading.replace("=", "_"))
                verdicts = rows(folder.resolve() / "claims.csv")
                assert cells[1] == verdicts[0]["seeds"], reading
                assert len(cells) - 2 == len(verdicts), reading
                for cell, v in zip(cells[2:], verdicts):
                    assert cell.split(" ")[0].strip("*") == v["verdict"], (reading, v["claim"])
                    low, high = [number(x) for x in re.findall(NUMBER, cell)]
                    assert (low, high) == pytest.approx((float(v["ci_low"]), float(v["ci_high"])), abs=5e-4 + 1e-9)
                study_readings.add(reading)
    assert policy_tables >= 2 and claims_tables >= 2
    # every committed reading folder is a row of a claims x readings table, and no row lacks its folder
    committed = {"headline"} | {f.name.replace("_", "=", 1) for f in (TABLES / env).iterdir()
                                if (f / "claims.csv").is_file()}
    assert study_readings == committed
