<?xml version="1.0" encoding="UTF-8"?>
<!-- Sloshing tank forced near resonance: a 1 m long tank with 0.5 m of water, its walls (three solid
     boxes, 0.06 m thick: 3 layers at the default dp) moved together sinusoidally along x at the first sloshing mode,
     omega1^2 = g k tanh(k d), k = pi / L: f1 = 0.855 Hz, amplitude 0.02 m, for 8 s (about 7 periods: the
     waves at the walls grow to run-ups of several times the amplitude). Gauges: the free surface 5 cm from
     each wall (elevation) and the pressure at the left wall 0.1 m above the floor.
     Default dp = 0.02 (1,250 fluid particles; about a minute on 2 cores); dp = 0.01 gives 5,000.
     One of the seed's four divergence-cleaning cases: compare option set DivCleanKp=10 with the default (off). -->
<case name="Sloshing2D" dim="2">
  <parameters>
    <parameter key="dp" value="0.02"/>
    <parameter key="hdp" value="1.5"/>
    <parameter key="rho0" value="1000"/>
    <parameter key="gamma" value="7"/>
    <parameter key="coefsound" value="20"/>
    <parameter key="gravity" value="0 0 -9.81"/>
    <parameter key="CFLnumber" value="0.2"/>
    <parameter key="StepAlgorithm" value="symplectic"/>
    <parameter key="Kernel" value="wendland"/>
    <parameter key="ViscoTreatment" value="artificial"/>
    <parameter key="Visco" value="0.01"/>
    <parameter key="DensityDT" value="fourtakas"/>
    <parameter key="DensityDTvalue" value="0.1"/>
    <parameter key="TimeMax" value="8"/>
    <parameter key="TimeOut" value="0.05"/>
  </parameters>
  <motions>
    <sinusoidal name="shake" amplitude="0.02 0" frequency="0.855"/>
  </motions>
  <geometry>
    <domain min="-0.3 0 -0.3" max="1.3 0 1.5"/>
    <solid min="-0.06 0 -0.06" max="0 0 1" motion="shake"/>
    <solid min="1 0 -0.06" max="1.06 0 1" motion="shake"/>
    <solid min="0 0 -0.06" max="1 0 0" motion="shake"/>
    <fluid min="0 0 0" max="1 0 0.5"/>
  </geometry>
  <gauges interval="0.01">
    <elevation name="eta_left" x="0.05" zmin="0.1" zmax="1.0"/>
    <elevation name="eta_right" x="0.95" zmin="0.1" zmax="1.0"/>
    <pressure name="p_left" point="0.03 0.1"/>
  </gauges>
</case>
