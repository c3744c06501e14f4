<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="shadergrade" tests="11" failures="0" errors="0">
  <testsuite name="sheet3" tests="11" failures="0" errors="0" skipped="0">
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
    <testcase classname="sheet3.gamma" name="build"></testcase>
    <testcase classname="sheet3.gamma" name="ball"></testcase>
    <testcase classname="sheet3.gamma" name="plane"></testcase>
    <testcase classname="sheet3.toon" name="build"></testcase>
    <testcase classname="sheet3.toon" name="ball"></testcase>
    <testcase classname="sheet3.toon" name="cube"></testcase>
    <testcase classname="sheet3.toon" name="plane"></testcase>
  </testsuite>
</testsuites>
