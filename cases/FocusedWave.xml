<?xml version="1.0" encoding="UTF-8"?>
<!-- A focused wave group (NewWave) from a piston wavemaker in a shortened PistonWaves flume (d = 0.66 m, end wall
     at x = 9 m behind a damping zone x = 6 .. 9 m). JONSWAP (gamma 3.3) shape, Tp = 1.5 s, band 0.33-2 Hz in 64
     components (regular bins: the next focus would come 38.4 s later), focusing at x = 3 m at t = 14 s with a linear
     crest of A = 0.05 m (k_p A = 0.1: mildly nonlinear), first order, ramp over 2 s.
     Theory: include/shoal/physics/wave_spectrum.hpp; tools/waves.py compares the crest at the focus gauge with A
     and its time with 14 s. Default dp = 0.01 m (A/dp = 5); issue 37's test runs dp = 0.005 (A/dp = 10). -->
<case name="FocusedWave" dim="2">
  <parameters>
    <parameter key="dp" value="0.01"/>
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
    <parameter key="TimeMax" value="16"/>
    <parameter key="TimeOut" value="1"/>
  </parameters>
  <motions>
    <piston name="paddle" wave="focused" spectrum="jonswap" amplitude="0.05" period="1.5" peakcoef="3.3" waves="64"
            fmin="0.3333" fmax="2" xfocus="3" tfocus="14" ramptime="2" depth="0.66" direction="1 0 0"/>
  </motions>
  <geometry>
    <domain min="-1 -0.5" max="10 2"/>
    <tank min="-0.5 0" max="9 1.0" layers="3"/>
    <solid min="-0.05 0" max="0 1.0" motion="paddle" comment="the piston, 5 particles thick at dp = 0.01"/>
    <fluid min="0 0" max="9 0.66"/>
  </geometry>
  <damping>
    <zone limitmin="6 0" limitmax="9 0" overlimit="1" redumax="10"/>
  </damping>
  <gauges interval="0.01">
    <elevation name="eta_x1" x="1" zmin="0.4" zmax="1.0"/>
    <elevation name="eta_x2" x="2" zmin="0.4" zmax="1.0"/>
    <elevation name="eta_x3" x="3" zmin="0.4" zmax="1.0"/>
    <elevation name="eta_x4" x="4" zmin="0.4" zmax="1.0"/>
  </gauges>
</case>
