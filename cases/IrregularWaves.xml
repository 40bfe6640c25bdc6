<?xml version="1.0" encoding="UTF-8"?>
<!-- Irregular waves from a piston wavemaker: a JONSWAP sea in the PistonWaves flume (d = 0.66 m, damping zone
     x = 11 .. 15.5 m in front of the end wall). Hs = 0.1 m, Tp = 2 s, gamma = 3.3, band 0.25-1.5 Hz in 32
     components on regular bins (the sea repeats after 1/df = 25.6 s, so one repetition is an exact sample of the
     target spectrum), seeded phases, first order (Biesel per component), ramp over 2 s.
     Theory: include/shoal/physics/wave_spectrum.hpp. tools/waves.py compares each gauge's spectrum (Hm0, Tp,
     Tm01, Tm02), its zero-crossing statistics and the reflection from the gauge pair at x = 2 and 2.3 m with the
     target. Default dp = 0.02 m (Hs/dp = 5); the validation runs dp = 0.01 (Hs/dp = 10, issue 37). The record
     analysed is t = 8 .. 33.6 s: after the ramp and the arrival of the slowest components at x = 6 m. -->
<case name="IrregularWaves" dim="2">
  <parameters>
    <parameter key="dp" value="0.02"/>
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
    <parameter key="TimeMax" value="33.6"/>
    <parameter key="TimeOut" value="1"/>
  </parameters>
  <motions>
    <piston name="paddle" wave="irregular" spectrum="jonswap" height="0.1" period="2" peakcoef="3.3" waves="32"
            fmin="0.25" fmax="1.5" discretization="regular" randomseed="37" ramptime="2" depth="0.66" direction="1 0 0"/>
  </motions>
  <geometry>
    <domain min="-1 -0.5" max="16.5 2"/>
    <tank min="-0.5 0" max="15.5 1.0" layers="3"/>
    <solid min="-0.06 0" max="0 1.0" motion="paddle" comment="the piston, 3 particles thick at dp = 0.02"/>
    <fluid min="0 0" max="15.5 0.66"/>
  </geometry>
  <damping>
    <zone limitmin="11 0" limitmax="15.5 0" overlimit="1" redumax="10"/>
  </damping>
  <gauges interval="0.02">
    <elevation name="eta_x2" x="2" zmin="0.4" zmax="1.0"/>
    <elevation name="eta_x2.3" x="2.3" zmin="0.4" zmax="1.0"/>
    <elevation name="eta_x4" x="4" zmin="0.4" zmax="1.0"/>
    <elevation name="eta_x6" x="6" zmin="0.4" zmax="1.0"/>
  </gauges>
</case>
