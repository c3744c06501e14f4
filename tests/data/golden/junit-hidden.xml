<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="shadergrade" tests="11" failures="1" errors="1">
  <testsuite name="sheet3" tests="11" failures="1" errors="1" skipped="0">
    <properties>
      <property name="renderer" value="llvmpipe (LLVM 15.0.6, 256 bits); OpenGL 4.5 (Core Profile) Mesa 22.3.6"/>
      <property name="backend" value="egl"/>
      <property name="gl_version" value="4.5 (Core Profile) Mesa 22.3.6"/>
      <property name="driver_version" value="Mesa 22.3.6"/>
      <property name="context" value="EGL 1.5 (Mesa Project), surfaceless platform"/>
    </properties>
    <testcase classname="sheet3.phong" name="build"></testcase>
    <testcase classname="sheet3.phong" name="ball"></testcase>
    <testcase classname="sheet3.phong" name="torus"></testcase>
    <testcase classname="sheet3.phong" name="knot"></testcase>
    <testcase classname="sheet3.phong" name="hidden-1"></testcase>
    <testcase classname="sheet3.phong" name="hidden-2"><failure type="image" message="0.96% of the pixels differ (96 px) in the upper middle (x 30-52, y 20-41); your image is darker there by 0.14 on average.">0.96% of the pixels differ (96 px) in the upper middle (x 30-52, y 20-41); your image is darker there by 0.14 on average.
mean FLIP 0.0094 (limit 0.05), differing 0.96% (limit 0.20%), weighted median 0.0056, max 0.732</failure></testcase>
    <testcase classname="sheet3.gamma" name="build"></testcase>
    <testcase classname="sheet3.gamma" name="ball"></testcase>
    <testcase classname="sheet3.gamma" name="plane"></testcase>
    <testcase classname="sheet3.gamma" name="hidden-1"></testcase>
    <testcase classname="sheet3.toon" name="build"><error type="timeout" message="Toon shading with outlines: timeout">student/sheet3: error: stopped at the time limit of 10 s per task: does a loop in the shader never end?
</error></testcase>
  </testsuite>
</testsuites>
