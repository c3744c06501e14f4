<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="shadergrade" tests="11" failures="3" errors="2">
  <testsuite name="sheet3" tests="11" failures="3" errors="2" skipped="2">
    <properties>
      <property name="renderer" value="llvmpipe (LLVM 15.0.6, 256 bits); OpenGL 4.5 (Core Profile) Mesa 22.3.6"/>
      <property name="backend" value="egl"/>
      <property name="gl_version" value="4.5 (Core Profile) Mesa 22.3.6"/>
      <property name="driver_version" value="Mesa 22.3.6"/>
      <property name="context" value="EGL 1.5 (Mesa Project), surfaceless platform"/>
    </properties>
    <testcase classname="sheet3.phong" name="build"></testcase>
    <testcase classname="sheet3.phong" name="ball"></testcase>
    <testcase classname="sheet3.phong" name="torus"><failure type="image" message="Your image matches a render where the interpolated normal is not renormalised: normalize(vNormal) in the fragment shader before you light with it.">4.12% of the pixels differ (412 px) in the upper left (x 12-47, y 14-45); your image is darker there by 0.12 on average.
mean FLIP 0.0187 (limit 0.05), differing 4.12% (limit 0.20%), weighted median 0.0112, max 0.732</failure><system-out>[[ATTACHMENT|out/phong/torus-diff.png]]</system-out></testcase>
    <testcase classname="sheet3.phong" name="knot"><failure type="image" message="Your image matches a render where the interpolated normal is not renormalised: normalize(vNormal) in the fragment shader before you light with it.">3.77% of the pixels differ (377 px) in the upper left (x 15-48, y 13-44); your image is darker there by 0.11 on average.
mean FLIP 0.0171 (limit 0.05), differing 3.77% (limit 0.20%), weighted median 0.0103, max 0.732</failure><system-out>[[ATTACHMENT|out/phong/knot-diff.png]]</system-out></testcase>
    <testcase classname="sheet3.gamma" name="build"><error type="error" message="Gamma correction: error">student/sheet3/gamma.frag:12:27: error: &#39;lienar&#39; : undeclared identifier
student/sheet3/gamma.frag:12:19: error: &#39;to_srgb&#39; : no matching overloaded function found
student/sheet3/gamma.frag:11:8: warning: &#39;c&#39; : variable is set but never used
</error></testcase>
    <testcase classname="sheet3.gamma" name="ball"><skipped message="not rendered: the task does not build"/></testcase>
    <testcase classname="sheet3.gamma" name="plane"><skipped message="not rendered: the task does not build"/></testcase>
    <testcase classname="sheet3.toon" name="build"></testcase>
    <testcase classname="sheet3.toon" name="ball"></testcase>
    <testcase classname="sheet3.toon" name="cube"><failure type="image" message="23.8% of the pixels differ (2,380 px) across most of the image; your image is darker there by 0.09 on average. Everywhere it is lit, your image is about 35% darker than the reference (0.65 times its colours): a uniform change of intensity. The mean error 0.061 is over the limit 0.05.">23.8% of the pixels differ (2,380 px) across most of the image; your image is darker there by 0.09 on average. Everywhere it is lit, your image is about 35% darker than the reference (0.65 times its colours): a uniform change of intensity. The mean error 0.061 is over the limit 0.05.
mean FLIP 0.0610 (limit 0.05), differing 23.8% (limit 0.10%), weighted median 0.0366, max 0.732</failure><system-out>[[ATTACHMENT|out/toon/cube-diff.png]]</system-out></testcase>
    <testcase classname="sheet3.toon" name="plane"><error type="render" message="not rendered: OpenGL reported GL_INVALID_OPERATION while drawing scene &#39;plane&#39;">error: OpenGL reported GL_INVALID_OPERATION while drawing scene &#39;plane&#39;
</error></testcase>
  </testsuite>
</testsuites>
