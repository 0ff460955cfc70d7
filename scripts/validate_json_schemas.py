#!/usr/bin/env python3
"""Validates what the engine writes against the JSON Schemas in docs/ (docs/testing.md).

Maps: every map of maps/library/ as `discoverage validate --normalised` rewrites it, and maps
written by `import-grid` from the ASCII and ROS grids of tests/data/. Traces: `discoverage run`
for every exploration strategy in both time modes, coverage, and the unicycle, on the
four-room map (short horizons), and one with its mapping log and analysis (`--analyse`).
Reports of the analysis subcommands (`lyapunov`, `verify`, `compare`, `field`) and the statistics of a
small batch (`stats`). Exit 0 if every file conforms, 1 naming each file and the
first violation otherwise, 77 (ctest: skipped) if the jsonschema module is missing.

    scripts/validate_json_schemas.py --cli build/cli/discoverage [--keep DIR]
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile

try:
    import jsonschema
except ImportError:
    print("validate_json_schemas: python3-jsonschema is not installed (scripts/setup.sh)")
    sys.exit(77)

ROOT = pathlib.Path(__file__).resolve().parent.parent


def load_schema(name):
    schema = json.loads((ROOT / "docs" / name).read_text())
    validator = jsonschema.validators.validator_for(schema)
    validator.check_schema(schema)
    return validator(schema)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", required=True, help="path to the discoverage executable")
    parser.add_argument("--keep", help="write the files here instead of a temporary folder")
    args = parser.parse_args()
    map_schema = load_schema("map-format.schema.json")
    trace_schema = load_schema("trace-format.schema.json")
    lyapunov_schema = load_schema("lyapunov.schema.json")
    analysis_schemas = {name: load_schema(f"{name}.schema.json")
                        for name in ["verify", "compare", "stats", "field"]}

    failures = []
    checked = 0

    def run(cmd):
        done = subprocess.run([args.cli] + cmd, capture_output=True, text=True)
        if done.returncode != 0:
            failures.append(f"discoverage {' '.join(cmd)}: exit {done.returncode}: "
                            f"{done.stderr.strip()}")
            return False
        return True

    def check(path, validator):
        nonlocal checked
        checked += 1
        try:
            document = json.loads(pathlib.Path(path).read_text())
        except (OSError, ValueError) as e:
            failures.append(f"{path}: not JSON: {e}")
            return
        error = jsonschema.exceptions.best_match(validator.iter_errors(document))
        if error is not None:
            where = "/".join(str(p) for p in error.absolute_path) or "(root)"
            failures.append(f"{path}: at {where}: {error.message[:300]}")

    with tempfile.TemporaryDirectory() as scratch:
        out = pathlib.Path(args.keep or scratch)
        out.mkdir(parents=True, exist_ok=True)
        library = sorted((ROOT / "maps" / "library").glob("*.json"))
        for m in library:
            check(m, map_schema)
        grids = ROOT / "tests" / "data" / "grids"
        for name in ["maze_61x41", "rooms_one_cell_doors", "random_blocks", "corridor"]:
            target = out / f"grid_{name}.json"
            if run(["import-grid", "--ascii", str(grids / f"{name}.txt"), "--resolution", "0.2",
                    "--out", str(target)]):
                check(target, map_schema)
        target = out / "grid_room_p2.json"
        if run(["import-grid", "--ros", str(grids / "room_p2.yaml"), "--out", str(target)]):
            check(target, map_schema)

        rooms = str(ROOT / "maps" / "library" / "four_rooms_15x10.json")
        common = ["--map", rooms, "--robots", "3", "--seed", "1", "--sensing-range", "2",
                  "--integration-range", "0.5", "--sigma", "2", "--speed", "0.2"]
        runs = []
        for strategy in ["centroidal", "orientation", "mindist"]:
            runs.append((f"{strategy}_discrete", ["--strategy", strategy, "--time", "discrete",
                                                  "--t-max", "15"]))
            runs.append((f"{strategy}_continuous", ["--strategy", strategy, "--time",
                                                    "continuous", "--t-max", "3",
                                                    "--epsilon", "0.1"]))
        runs.append(("coverage_cover", ["--strategy", "coverage-cover", "--time", "continuous",
                                        "--t-max", "3"]))
        runs.append(("centroidal_unicycle", ["--strategy", "centroidal", "--time", "continuous",
                                             "--dynamics", "unicycle", "--t-max", "3"]))
        for name, flags in runs:
            target = out / f"trace_{name}.json"
            if run(["run"] + common + flags + ["--out", str(target)]):
                check(target, trace_schema)

        # The analysis module (docs/analysis.md): a trace with its mapping log and analysis,
        # and the reports of the analysis subcommands.
        analysed = out / "trace_analysed.json"
        if run(["run"] + common + ["--time", "discrete", "--t-max", "10", "--analyse",
                                   "--out", str(analysed)]):
            check(analysed, trace_schema)
            report = out / "lyapunov.json"
            if run(["lyapunov", str(analysed), "--out", str(report)]):
                check(report, lyapunov_schema)

        def run_stdout(cmd, target):
            done = subprocess.run([args.cli] + cmd, capture_output=True, text=True)
            if done.returncode != 0:
                failures.append(f"discoverage {' '.join(cmd)}: exit {done.returncode}: "
                                f"{done.stderr.strip()}")
                return False
            pathlib.Path(target).write_text(done.stdout)
            return True

        passage = str(ROOT / "maps" / "library" / "passage_1.2.json")
        target = out / "verify.json"
        if run_stdout(["verify", passage, "--robots", "2", "--integration-range", "0.25",
                       "--sensing-range", "2", "--sagitta", "0.05", "--time", "discrete",
                       "--t-max", "40", "--simulate", "2", "--json"], target):
            check(target, analysis_schemas["verify"])
        target = out / "compare.json"
        if run_stdout(["compare"] + common + ["--t-max", "6", "--sagitta", "0.05",
                                              "--steps", "0.1,0.2", "--json"], target):
            check(target, analysis_schemas["compare"])
        state = out / "state.json"
        state.write_text(json.dumps({"sensed": [[7.0, 7.5]], "robots": [[7.0, 7.5]]}))
        target = out / "field.json"
        if run_stdout(["field", "--map", str(ROOT / "maps" / "library" / "convex_15x10.json"),
                       "--state", str(state), "--sagitta", "0.05", "--resolution", "0.5",
                       "--json"], target):
            check(target, analysis_schemas["field"])
        batch = out / "batch.json"
        batch.write_text(json.dumps({"base": {"map": rooms, "time": "discrete", "robots": 2,
                                              "sagitta": 0.05, "t_max": 8},
                                     "vary": {"strategy": ["mindist", "centroidal"]},
                                     "runs": 2, "seed": 1}))
        results = out / "results.jsonl"
        results.unlink(missing_ok=True)
        target = out / "stats.json"
        if run(["batch", str(batch), "--out", str(results), "--jobs", "1"]) and \
                run_stdout(["stats", str(results), "--json"], target):
            check(target, analysis_schemas["stats"])

    for f in failures:
        print("validate_json_schemas: " + f)
    print(f"validate_json_schemas: {checked} files checked, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
