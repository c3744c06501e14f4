# shadergrade as a GitHub Classroom assignment's autograding: in the
# assignment's template repository (a folder `shadergrade kit` wrote), put
# this file at .github/workflows/classroom.yml and remove
# .github/workflows/shadergrade.yml, which would build and check a second
# time. On every push it builds the harness in a Debian 12 container as
# github-workflow.yml does, checks the shaders in student/, keeps report.html
# and the diff images as the run's artifact, and hands the result to
# Classroom's autograding reporter, which records the points and makes the
# run red while a task fails. The workflow's and the job's names are those of
# Classroom's own template.
name: Autograding Tests
on: [push, repository_dispatch, workflow_dispatch]
# What the reporter needs to post the points.
permissions:
  checks: write
  actions: read
  contents: read
jobs:
  run-autograding-tests:
    runs-on: ubuntu-latest
    container: debian:12
    # Classroom's own commit that creates the student's repository is not graded.
    if: github.actor != 'github-classroom[bot]'
    steps:
      - uses: actions/checkout@v4
      - name: Install the Debian packages and build
        run: |
          scripts/setup.sh
          cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSHADERGRADE_BUILD_TESTS=OFF -DSHADERGRADE_BUILD_BENCHMARKS=OFF
          cmake --build build -j "$(nproc)"
      - name: Check the shaders
        # The reporter reads this step's output `result`, by the step's id.
        id: shadergrade
        # `shadergrade check` exits 0 when every task passes, 1 when a task
        # fails, 2 when it could not grade (a setup error, not the
        # student's) and 3 when a task ran out of time. The result file says
        # the same as its status (pass, fail, error), and the reporter makes
        # the job red on fail and error, so the exit code only goes to the
        # log: a failing step here would stop the job before the reporter
        # records the points. Without a result file (the check did not
        # start, or died), an error result stands in, which the reporter can
        # read and shows.
        run: |
          code=0
          build/bin/shadergrade check --out out --html out/report.html --classroom out/classroom.b64 || code=$?
          echo "shadergrade check exited with $code"
          if [ ! -s out/classroom.b64 ]; then
            mkdir -p out
            printf '%s' '{"version":1,"status":"error","max_score":0,"tests":[{"name":"shadergrade","status":"error","score":0,"max_score":0,"message":"shadergrade check wrote no result; its log above says why"}]}' | base64 -w 0 > out/classroom.b64
          fi
          echo "result=$(cat out/classroom.b64)" >> "$GITHUB_OUTPUT"
      - name: Keep the report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: shadergrade-report
          path: out/
          if-no-files-found: ignore
      - name: Autograding Reporter
        uses: education/autograding-grading-reporter@v1
        env:
          # <RUNNER>_RESULTS for each runner named below.
          SHADERGRADE_RESULTS: "${{ steps.shadergrade.outputs.result }}"
        with:
          runners: shadergrade
