<?xml version="1.0" encoding="UTF-8"?>
<!-- A seed of the fuzz corpus in DualSPHysics' case format (written for Shoal's tests, not a DualSPHysics file):
     a 2D water column drawn on GenCase's lattice in a tank of three faces. -->
<case>
  <casedef>
    <constantsdef>
      <gravity x="0" y="0" z="-9.81"/>
      <rhop0 value="1000"/>
      <rhopgradient value="2"/>
      <hswl value="0" auto="true"/>
      <gamma value="7"/>
      <speedsystem value="0" auto="true"/>
      <coefsound value="20"/>
      <speedsound value="0" auto="true"/>
      <coefh value="1.0"/>
      <_hdp value="2"/>
      <cflnumber value="0.2"/>
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="9"/>
    <geometry>
      <definition dp="0.05">
        <pointmin x="-0.5" y="0" z="-0.5"/>
        <pointmax x="2" y="0" z="2"/>
      </definition>
      <commands>
        <mainlist>
          <setshapemode>dp | bound</setshapemode>
          <setdrawmode mode="full"/>
          <setmkfluid mk="0"/>
          <drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0"/><size x="0.5" y="2" z="0.5"/></drawbox>
          <setmkbound mk="0"/>
          <move x="0" y="0" z="0"/>
          <drawbox><boxfill>bottom | left | right</boxfill><point x="0" y="-1" z="0"/><endpoint x="1" y="1" z="1"/></drawbox>
          <matrixreset/>
          <setmkvoid/>
          <drawbox><boxfill>solid</boxfill><point x="0.2" y="-1" z="0"/><size x="0.1" y="2" z="0.1"/></drawbox>
          <shapeout file="Tank"/>
        </mainlist>
      </commands>
    </geometry>
  </casedef>
  <execution>
    <special><gauges/></special>
    <parameters>
      <parameter key="StepAlgorithm" value="2"/>
      <parameter key="Visco" value="0.01"/>
      <parameter key="DensityDT" value="2"/>
      <parameter key="Boundary" value="1"/>
      <parameter key="TimeMax" value="0.1"/>
      <parameter key="TimeOut" value="0.05"/>
      <simulationdomain>
        <posmin x="default" y="default" z="default"/>
        <posmax x="default" y="default" z="default + 50%"/>
      </simulationdomain>
    </parameters>
  </execution>
</case>
