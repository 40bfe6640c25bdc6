<?xml version="1.0" encoding="UTF-8"?>
<!-- cases/PistonWaves.xml written as a DualSPHysics case definition (for issue 36's tests; written for Shoal
     from the layout of DualSPHysics' format files, ../shared/dualsphysics-cases/_FmtXML_WavePaddles.xml,
     _FmtXML_Damping.xml and _FmtXML_Gauges.xml). The lattice starts at pointmin so that its nodes fall where
     Shoal's generator puts PistonWaves' particles at dp 0.03: fluid at 0.015 + k dp, the piston three layers
     at x = -0.075, -0.045, -0.015, the floor three layers below z = 0. Box ends sit between nodes (never on
     a half node) so that GenCase's rounding rule picks the node it should. The far wall is 0.01 m further
     out than Shoal's tank wall (it stands on the lattice), inside the damping zone. -->
<case>
  <casedef>
    <constantsdef>
      <gravity x="0" y="0" z="-9.81"/>
      <rhop0 value="1000"/>
      <hswl value="0" auto="true"/>
      <gamma value="7"/>
      <speedsystem value="0" auto="true"/>
      <coefsound value="20"/>
      <speedsound value="0" auto="true"/>
      <coefh value="1.2"/>
      <hdp value="1.7" comment="PistonWaves' h/dp (coefh 1.2 is h/dp 1.697 in 2D)"/>
      <cflnumber value="0.2"/>
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="9"/>
    <geometry>
      <definition dp="0.03">
        <pointmin x="-0.585" y="0" z="-0.105"/>
        <pointmax x="16.6" y="0" z="1.2"/>
      </definition>
      <commands>
        <mainlist>
          <setshapemode>actual | dp | bound</setshapemode>
          <setdrawmode mode="full"/>
          <setmkfluid mk="0"/>
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0.005" y="0" z="0.005"/>
            <endpoint x="15.47" y="0" z="0.65"/>
          </drawbox>
          <setmkbound mk="0"/>
          <drawbox comment="the floor, three layers">
            <boxfill>solid</boxfill>
            <point x="-0.6" y="0" z="-0.08"/>
            <endpoint x="15.59" y="0" z="-0.01"/>
          </drawbox>
          <drawbox comment="the wall behind the piston">
            <boxfill>solid</boxfill>
            <point x="-0.6" y="0" z="-0.08"/>
            <endpoint x="-0.52" y="0" z="0.98"/>
          </drawbox>
          <drawbox comment="the far wall">
            <boxfill>solid</boxfill>
            <point x="15.515" y="0" z="-0.08"/>
            <endpoint x="15.59" y="0" z="0.98"/>
          </drawbox>
          <setmkbound mk="10"/>
          <drawbox comment="the piston, three layers">
            <boxfill>solid</boxfill>
            <point x="-0.085" y="0" z="0.005"/>
            <endpoint x="-0.005" y="0" z="0.98"/>
          </drawbox>
          <shapeout file=""/>
        </mainlist>
      </commands>
    </geometry>
    <motion>
      <objreal ref="10">
        <begin mov="1" start="0"/>
        <mvnull id="1"/>
      </objreal>
    </motion>
  </casedef>
  <execution>
    <special>
      <wavepaddles>
        <piston>
          <mkbound value="10"/>
          <start value="0"/>
          <duration value="0"/>
          <depth value="0.66"/>
          <pistondir x="1" y="0" z="0"/>
          <waveorder value="2"/>
          <waveheight value="0.15"/>
          <waveperiod value="2"/>
          <gainstroke value="1"/>
          <phase value="0"/>
          <ramp value="1"/>
        </piston>
      </wavepaddles>
      <damping>
        <dampingzone>
          <limitmin x="11" y="0" z="0"/>
          <limitmax x="15.5" y="0" z="0"/>
          <overlimit value="1"/>
          <redumax value="10"/>
        </dampingzone>
      </damping>
      <gauges>
        <default>
          <computedt value="0.02"/>
          <output value="true"/>
        </default>
        <swl name="eta_x2"><point0 x="2" y="0" z="0.4"/><point2 x="2" y="0" z="1.0"/></swl>
        <swl name="eta_x5"><point0 x="5" y="0" z="0.4"/><point2 x="5" y="0" z="1.0"/></swl>
        <swl name="eta_x6"><point0 x="6" y="0" z="0.4"/><point2 x="6" y="0" z="1.0"/></swl>
        <swl name="eta_x6.5"><point0 x="6.5" y="0" z="0.4"/><point2 x="6.5" y="0" z="1.0"/></swl>
        <swl name="eta_x7"><point0 x="7" y="0" z="0.4"/><point2 x="7" y="0" z="1.0"/></swl>
        <swl name="eta_x10"><point0 x="10" y="0" z="0.4"/><point2 x="10" y="0" z="1.0"/></swl>
        <velocity name="vel_x6_z0.4"><point x="6" y="0" z="0.4"/></velocity>
      </gauges>
    </special>
    <parameters>
      <parameter key="StepAlgorithm" value="1" comment="1: Verlet"/>
      <parameter key="Kernel" value="2" comment="2: Wendland"/>
      <parameter key="ViscoTreatment" value="1" comment="1: artificial"/>
      <parameter key="Visco" value="0.01"/>
      <parameter key="ViscoBoundFactor" value="0"/>
      <parameter key="DensityDT" value="2" comment="2: Fourtakas"/>
      <parameter key="DensityDTvalue" value="0.1"/>
      <parameter key="TimeMax" value="30"/>
      <parameter key="TimeOut" value="0.5"/>
      <simulationdomain>
        <posmin x="-1" y="0" z="-0.5"/>
        <posmax x="16.5" y="0" z="2"/>
      </simulationdomain>
    </parameters>
  </execution>
</case>
