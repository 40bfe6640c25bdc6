<?xml version="1.0" encoding="UTF-8"?>
<!-- 3D dam break on a box obstacle, SPHERIC benchmark Test 2 (Kleefsman et al. 2005, J. Comput. Phys.
     206:363; Issa & Violeau 2006): tank 3.22 x 1.0 x 1.0 m with an open roof, water 1.228 m long
     (x = 1.992..3.22) x 1.0 m wide x 0.55 m high, box 0.161 x 0.403 x 0.161 m at x = 0.6635..0.8245,
     y = 0.295..0.698. Experimental pressures and heights: ../shared/validation/
     dambreak3d_SPHERIC_Test2_Kleefsman2005_experiment.csv.
     Coarse by default (dp = 0.025: about 43,000 fluid particles); the peer's GPU runs use dp = 0.0085
     and 0.004 with the cubic spline and h/dp = 1.732. -->
<case name="DamBreak3D" dim="3">
  <parameters>
    <parameter key="dp" value="0.025"/>
    <parameter key="hdp" value="1.5"/>
    <parameter key="coefsound" value="20"/>
    <parameter key="StepAlgorithm" value="symplectic"/>
    <parameter key="Kernel" value="wendland"/>
    <parameter key="Visco" value="0.1"/>
    <parameter key="DensityDT" value="fourtakas"/>
    <parameter key="TimeMax" value="2.0"/>
    <parameter key="TimeOut" value="0.05"/>
  </parameters>
  <geometry>
    <domain min="-0.1 -0.1 -0.1" max="3.32 1.1 1.5"/>
    <tank min="0 0 0" max="3.22 1.0 1.0" layers="3"/>
    <solid min="0.6635 0.295 0" max="0.8245 0.698 0.161" comment="the obstacle box"/>
    <fluid min="1.992 0 0" max="3.22 1.0 0.55"/>
  </geometry>
</case>
