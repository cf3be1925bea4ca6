# GitHub Classroom: every push to a student's repository grades their exercises and publishes
# the score (the job summary shows the report; the "Points" line is what Classroom reads).
# Runs in Debian 12, whose packages the tutorial is built and measured with.
name: shadelab grading
on:
  push:
  workflow_dispatch:
permissions:
  contents: read
jobs:
  grade:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 30
    steps:
      - uses: actions/checkout@v4
      - name: Build (installs the Debian packages on first use)
        run: ./shadelab build
      - name: Grade
        shell: bash
        run: |
          set +e
          ./shadelab grade --format text --out grade > report.txt
          status=$?
          set -e
          cat report.txt
          points=$(python3 -c "import json; r = json.load(open('grade/results.json')); \
            print(f\"{r['score']:g}/{10 * len({t['name'].split('/')[0] for t in r['tests']})}\")")
          echo "Points $points"
          { echo "## shadelab: $points"; echo; echo '```'; cat report.txt; echo '```'; } \
            >> "$GITHUB_STEP_SUMMARY"
          echo "::notice title=Points::$points"
          exit $status
      - name: Keep the report (HTML with images)
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: shadelab-report
          path: grade/report.html
