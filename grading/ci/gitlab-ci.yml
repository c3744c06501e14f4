# shadergrade on every push: checks the shaders in student/ in a Debian 12
# image, and keeps report.html and the diff images as artifacts; GitLab
# shows the JUnit XML in the merge request and the pipeline's Tests tab,
# with the diff image of each failing scene.
#
# The harness is built once, as a .deb (`make package`), and kept in the
# cache named after the harness's sources: a push that changes only shaders
# installs the cached package (its runtime libraries only) instead of
# installing the build tools and compiling.
shadergrade:
  image: debian:12
  cache:
    key: shadergrade-debian12
    paths:
      - package/
  script:
    - harness=$(cat CMakeLists.txt Makefile $(find scripts harness -type f | LC_ALL=C sort) | sha256sum | cut -c1-16)
    - |
      if [ ! -f "package/$harness.deb" ]; then
        scripts/setup.sh && make package
        rm -rf package && mkdir -p package
        cp build/shadergrade_*.deb "package/$harness.deb"
      fi
    - apt-get update -q
    - DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "./package/$harness.deb"
    - shadergrade check --out out --html out/report.html --junit out/junit.xml --color never
  artifacts:
    when: always
    expose_as: shadergrade report
    paths:
      - out/
    reports:
      junit: out/junit.xml
