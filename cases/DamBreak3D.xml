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
  <!-- The experiment's sensors (tools/spheric2.py compares them): H1-H4 water height on vertical lines at y = 0.5;
       P1-P4 on the box's upstream face (x = 0.8245) and P5-P8 on its top (z = 0.161), y = 0.5. A pressure gauge
       is a Shepard interpolation of the fluid, so each P point sits 0.01 m off the face into the water (the
       sensors' radius is 4.5 mm), and it counts from a kernel sum of 0.2 (P1 is 0.021 m above the floor: at the
       floor-box corner the fluid fills about a quarter of its kernel). P1w-P8w read the wall particles' pressure at
       the sensors themselves, on the faces (meaningful with mDBC, whose walls carry the fluid's pressure). -->
  <gauges interval="0.001">
    <elevation name="H1" x="0.496" y="0.5" zmin="0" zmax="1.0"/>
    <elevation name="H2" x="0.992" y="0.5" zmin="0" zmax="1.0"/>
    <elevation name="H3" x="1.488" y="0.5" zmin="0" zmax="1.0"/>
    <elevation name="H4" x="2.638" y="0.5" zmin="0" zmax="1.0"/>
    <pressure name="P1" point="0.8345 0.5 0.021" threshold="0.2"/>
    <pressure name="P2" point="0.8345 0.5 0.061" threshold="0.2"/>
    <pressure name="P3" point="0.8345 0.5 0.101" threshold="0.2"/>
    <pressure name="P4" point="0.8345 0.5 0.141" threshold="0.2"/>
    <pressure name="P5" point="0.8035 0.5 0.171" threshold="0.2"/>
    <pressure name="P6" point="0.7635 0.5 0.171" threshold="0.2"/>
    <pressure name="P7" point="0.7235 0.5 0.171" threshold="0.2"/>
    <pressure name="P8" point="0.6835 0.5 0.171" threshold="0.2"/>
    <pressure name="P1w" point="0.8245 0.5 0.021" of="walls" threshold="0.2"/>
    <pressure name="P2w" point="0.8245 0.5 0.061" of="walls" threshold="0.2"/>
    <pressure name="P3w" point="0.8245 0.5 0.101" of="walls" threshold="0.2"/>
    <pressure name="P4w" point="0.8245 0.5 0.141" of="walls" threshold="0.2"/>
    <pressure name="P5w" point="0.8035 0.5 0.161" of="walls" threshold="0.2"/>
    <pressure name="P6w" point="0.7635 0.5 0.161" of="walls" threshold="0.2"/>
    <pressure name="P7w" point="0.7235 0.5 0.161" of="walls" threshold="0.2"/>
    <pressure name="P8w" point="0.6835 0.5 0.161" of="walls" threshold="0.2"/>
  </gauges>
</case>
