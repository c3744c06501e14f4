# shadergrade on every push: checks the shaders in student/ in a Debian 12
# container, and keeps report.html, the JUnit XML and the diff images as the
# run's artifact. The run is red while a task fails.
#
# The harness is built once, as a .deb (`make package`), and cached under a
# key of the harness's sources and the release: a push that changes only
# shaders installs the cached package (its runtime libraries only) instead
# of installing the build tools and compiling.
name: shadergrade
on: [push, pull_request, workflow_dispatch]
jobs:
  check:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - name: Find the cached harness
        id: harness
        uses: actions/cache@v4
        with:
          path: package/
          key: shadergrade-debian12-${{ hashFiles('CMakeLists.txt', 'Makefile', 'scripts/**', 'harness/**') }}
      - name: Build the harness (first push, or the harness changed)
        if: steps.harness.outputs.cache-hit != 'true'
        run: |
          scripts/setup.sh && make package
          mkdir -p package && cp build/shadergrade_*.deb package/
      - name: Install the harness
        run: |
          apt-get update -q
          DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends ./package/shadergrade_*.deb
      - name: Check the shaders
        # Compile errors appear on the files' lines; the summary on the run's page.
        run: shadergrade check --out out --html out/report.html --junit out/junit.xml
      - name: Keep the report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: shadergrade-report
          path: out/
          if-no-files-found: ignore
