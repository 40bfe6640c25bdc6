<?xml version="1.0" encoding="UTF-8"?>
<!-- A solitary wave from a piston wavemaker (Goring's trajectory) in a 2D flume of depth d = 0.3 m: H = 0.06 m
     (H/d = 0.2), stroke sqrt(16 H d / 3) = 0.31 m. It runs 10 depths past the first gauge (x = 1.5 .. 4.5 m) to an
     end wall at x = 7 m. Theory (Boussinesq/Rayleigh): eta = H sech^2(kappa (x - c t)), kappa = sqrt(3H/(4d^3)),
     c = sqrt(g (d + H)) = 1.88 m/s; include/shoal/physics/solitary_wave.hpp. tools/waves.py measures the crest
     height at each gauge and the celerity between gauges. Default dp = 0.006 m (H/dp = 10). -->
<case name="SolitaryWave" dim="2">
  <parameters>
    <parameter key="dp" value="0.006"/>
    <parameter key="hdp" value="1.7" comment="DualSPHysics coefh = 1.2 in 2D"/>
    <parameter key="coefsound" value="20"/>
    <parameter key="StepAlgorithm" value="verlet"/>
    <parameter key="Kernel" value="wendland"/>
    <parameter key="ViscoTreatment" value="artificial"/>
    <parameter key="Visco" value="0.01"/>
    <parameter key="ViscoBoundFactor" value="0"/>
    <parameter key="DensityDT" value="fourtakas"/>
    <parameter key="DensityDTvalue" value="0.1"/>
    <parameter key="CFLnumber" value="0.2"/>
    <parameter key="TimeMax" value="5"/>
    <parameter key="TimeOut" value="0.25"/>
  </parameters>
  <motions>
    <piston name="paddle" wave="solitary" height="0.06" depth="0.3" start="0.2" direction="1 0 0"/>
  </motions>
  <geometry>
    <domain min="-1 -0.5" max="8 1"/>
    <tank min="-0.5 0" max="7 0.6" layers="3"/>
    <solid min="-0.04 0" max="0 0.6" motion="paddle" comment="the piston, 6 particles thick at dp = 0.006"/>
    <fluid min="0 0" max="7 0.3"/>
  </geometry>
  <gauges interval="0.005">
    <elevation name="eta_x1.5" x="1.5" zmin="0.15" zmax="0.6"/>
    <elevation name="eta_x3" x="3" zmin="0.15" zmax="0.6"/>
    <elevation name="eta_x4.5" x="4.5" zmin="0.15" zmax="0.6"/>
  </gauges>
</case>
