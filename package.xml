<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hfvc</name>
  <version>0.1.0</version>
  <description>Hybrid force-velocity control (Hou and Mason, ICRA 2019): solver library, real-time
    controller for the ABB IRB120 over EGM/RWS with an ATI Mini-40, and a simulated cell.</description>
  <maintainer email="hfvc@example.org">hfvc developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>
  <depend>eigen</depend>
  <depend>nlopt</depend>
  <depend>coinor-libipopt-dev</depend>
  <depend>urdfdom</depend>
  <depend>protobuf-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json-dev</depend>
  <depend>fmt</depend>
  <depend>spdlog</depend>
  <depend>libcurl-dev</depend>
  <build_depend>cli11</build_depend>
  <build_depend>libmujoco-dev</build_depend>
  <test_depend>gtest</test_depend>
  <test_depend>gmock</test_depend>
  <test_depend>benchmark</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
