# shadergrade on every push: builds the harness in a Debian 12 container,
# checks the shaders in student/, and keeps report.html, the JUnit XML and
# the diff images as the run's artifact. The run is red while a task fails.
name: shadergrade
on: [push, pull_request, workflow_dispatch]
jobs:
  check:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - name: Install the Debian packages and build
        run: |
          scripts/setup.sh
          cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSHADERGRADE_BUILD_TESTS=OFF -DSHADERGRADE_BUILD_BENCHMARKS=OFF
          cmake --build build -j "$(nproc)"
      - name: Check the shaders
        # Compile errors appear on the files' lines; the summary on the run's page.
        run: build/bin/shadergrade check --out out --html out/report.html --junit out/junit.xml
      - name: Keep the report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: shadergrade-report
          path: out/
          if-no-files-found: ignore
