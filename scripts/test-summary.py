#!/usr/bin/python3
"""Sums the JUnit XML files under a catkin test_results folder and prints one
'N passed, N failed' line, after each failure with the first lines of what it
reported (a CI log keeps only its tail); exits 1 when a test failed, was
skipped (a failed set-up skips a whole suite) or none ran."""
import pathlib
import sys
import xml.etree.ElementTree as ElementTree

REPORTED_LINES = 12


def first_lines(report) -> str:
    text = (report.get("message") or "") + "\n" + (report.text or "")
    lines = [line for line in text.splitlines() if line.strip()][:REPORTED_LINES]
    return "".join(f"\n    {line[:300]}" for line in lines)


def main(results_dir: str) -> int:
    passed = failed = skipped = 0
    failures = []
    files = sorted(pathlib.Path(results_dir).rglob("*.xml"))
    for path in files:
        root = ElementTree.parse(path).getroot()
        for suite in root.iter("testsuite"):
            # rosunit's runner counts a failed unittest subTest in the suite's
            # attributes only, with no <failure> under its test case.
            reported = int(suite.get("failures", 0)) + int(suite.get("errors", 0))
            shown = sum(1 for case in suite.iter("testcase") if case.find("failure") is not None or case.find("error") is not None)
            if reported > shown:
                failed += reported - shown
                failures.append(f"{path.name}: {suite.get('name')} reports {reported - shown} failure(s) no test case shows")
        for case in root.iter("testcase"):
            name = f"{case.get('classname')}.{case.get('name')}"
            report = case.find("failure") if case.find("failure") is not None else case.find("error")
            if report is not None:
                failed += 1
                failures.append(f"{path.name}: {name}" + first_lines(report))
            elif case.find("skipped") is not None:
                skipped += 1
                failures.append(f"{path.name}: {name} (skipped)")
            else:
                passed += 1
    for failure in failures:
        print(f"FAILED: {failure}")
    if not files:
        print(f"no test results under {results_dir}")
    print(f"{passed} passed, {failed} failed" + (f", {skipped} skipped" if skipped else ""))
    return 0 if files and failed == 0 and skipped == 0 and passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
