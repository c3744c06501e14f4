# shadergrade on every push: builds the harness in a Debian 12 image, checks
# the shaders in student/, and keeps report.html and the diff images as
# artifacts; GitLab shows the JUnit XML in the merge request and the
# pipeline's Tests tab, with the diff image of each failing scene.
shadergrade:
  image: debian:12
  script:
    - scripts/setup.sh
    - cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSHADERGRADE_BUILD_TESTS=OFF -DSHADERGRADE_BUILD_BENCHMARKS=OFF
    - cmake --build build -j "$(nproc)"
    - build/bin/shadergrade check --out out --html out/report.html --junit out/junit.xml --color never
  artifacts:
    when: always
    expose_as: shadergrade report
    paths:
      - out/
    reports:
      junit: out/junit.xml
