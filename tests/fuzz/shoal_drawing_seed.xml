<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by shoal convert from tests/data/PistonWaves_Def.xml (docs/dualsphysics-cases.md).
     note: tests/data/PistonWaves_Def.xml:75: &lt;piston&gt;: the ramp over 1.000000 periods is Shoal's smooth (quintic) ramp; DualSPHysics' ramp is in its closed wave library and may differ in shape
     note: tests/data/PistonWaves_Def.xml:97: &lt;gauges&gt;: Shoal writes every gauge to gauges/&lt;name&gt;.csv over the whole run (output, outputdt and the time windows are not read) -->
<case name="PistonWaves" dim="2">
  <parameters>
    <parameter key="CFLnumber" value="0.2" comment="from tests/data/PistonWaves_Def.xml:21"/>
    <parameter key="DensityDT" value="2" comment="from tests/data/PistonWaves_Def.xml:117"/>
    <parameter key="DensityDTvalue" value="0.1" comment="from tests/data/PistonWaves_Def.xml:118"/>
    <parameter key="Kernel" value="2" comment="from tests/data/PistonWaves_Def.xml:113"/>
    <parameter key="StepAlgorithm" value="1" comment="from tests/data/PistonWaves_Def.xml:112"/>
    <parameter key="TimeMax" value="30" comment="from tests/data/PistonWaves_Def.xml:119"/>
    <parameter key="TimeOut" value="0.5" comment="from tests/data/PistonWaves_Def.xml:120"/>
    <parameter key="Visco" value="0.01" comment="from tests/data/PistonWaves_Def.xml:115"/>
    <parameter key="ViscoBoundFactor" value="0" comment="from tests/data/PistonWaves_Def.xml:116"/>
    <parameter key="ViscoTreatment" value="1" comment="from tests/data/PistonWaves_Def.xml:114"/>
    <parameter key="coefsound" value="20" comment="from tests/data/PistonWaves_Def.xml:17"/>
    <parameter key="dp" value="0.03" comment="from tests/data/PistonWaves_Def.xml:25"/>
    <parameter key="gamma" value="7" comment="from tests/data/PistonWaves_Def.xml:15"/>
    <parameter key="gravity" value="0 0 -9.8100000000000005" comment="from tests/data/PistonWaves_Def.xml:12"/>
    <parameter key="hdp" value="1.7" comment="from tests/data/PistonWaves_Def.xml:20"/>
    <parameter key="rho0" value="1000" comment="from tests/data/PistonWaves_Def.xml:13"/>
  </parameters>
  <motions>
    <piston name="piston_mk10" height="0.15" period="2" depth="0.66" order="2" phase="0" start="0" duration="0" ramp="1" gain="1" direction="1 0" gravity="9.81"/>
  </motions>
  <geometry>
    <domain min="-1.015 -0.515" max="16.515 2.015"/>
    <drawing pointmin="-0.585 0 -0.105" pointmax="16.6 0 1.2">
      <box draw="fluid" mk="0" min="0.005 0 0.005" max="15.47 0 0.65" faces="solid" comment="tests/data/PistonWaves_Def.xml:34"/>
      <box draw="bound" mk="0" min="-0.6 0 -0.08" max="15.59 0 -0.01" faces="solid" comment="tests/data/PistonWaves_Def.xml:40"/>
      <box draw="bound" mk="0" min="-0.6 0 -0.08" max="-0.52 0 0.98" faces="solid" comment="tests/data/PistonWaves_Def.xml:45"/>
      <box draw="bound" mk="0" min="15.515 0 -0.08" max="15.59 0 0.98" faces="solid" comment="tests/data/PistonWaves_Def.xml:50"/>
      <box draw="bound" mk="10" min="-0.085 0 0.005" max="-0.005 0 0.98" faces="solid" comment="tests/data/PistonWaves_Def.xml:56"/>
      <moving mk="10" motion="piston_mk10"/>
    </drawing>
  </geometry>
  <damping>
    <zone limitmin="11 0" limitmax="15.5 0" overlimit="1" redumax="10" factor="1 1"/>
  </damping>
  <gauges interval="0.02">
    <elevation name="eta_x2" x="2" zmin="0.4" zmax="1"/>
    <elevation name="eta_x5" x="5" zmin="0.4" zmax="1"/>
    <elevation name="eta_x6" x="6" zmin="0.4" zmax="1"/>
    <elevation name="eta_x6.5" x="6.5" zmin="0.4" zmax="1"/>
    <elevation name="eta_x7" x="7" zmin="0.4" zmax="1"/>
    <elevation name="eta_x10" x="10" zmin="0.4" zmax="1"/>
    <velocity name="vel_x6_z0.4" point="6 0.4"/>
  </gauges>
</case>
