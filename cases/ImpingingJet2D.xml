<?xml version="1.0" encoding="UTF-8"?>
<!-- Impinging jet (the seed's divergence-cleaning case, Fourtakas et al. 2025): a plane water jet of width
     D = 0.1 m and length 5 D moving down at V = 5 m/s onto a flat plate (the floor of a wide tank), without
     gravity. Its front touches the plate at t = 0, so t is the time after impact; the impact pressure
     rho0 c0 V rings through the jet as acoustic waves while the jet turns into two wall jets.
     c0 = 50 m/s = 10 V (Mach 0.1). The seed shows pressure and div u at t = 0.002 s and 0.015 s.
     Default dp = 0.005 (D/dx = 20, 2,000 fluid particles); the paper's D/dx = 60 is option set dp=0.0016666666667.
     Compare option set DivCleanKp=0 (off) with the default DivCleanKp=10. -->
<case name="ImpingingJet2D" dim="2">
  <parameters>
    <parameter key="dp" value="0.005"/>
    <parameter key="hdp" value="1.5"/>
    <parameter key="rho0" value="1000"/>
    <parameter key="gamma" value="7"/>
    <parameter key="speedsound" value="50" comment="10 V"/>
    <parameter key="gravity" value="0 0 0"/>
    <parameter key="rhopgradient" value="uniform"/>
    <parameter key="CFLnumber" value="0.2"/>
    <parameter key="StepAlgorithm" value="symplectic"/>
    <parameter key="Kernel" value="wendland"/>
    <parameter key="ViscoTreatment" value="artificial"/>
    <parameter key="Visco" value="0.01"/>
    <parameter key="DensityDT" value="molteni"/>
    <parameter key="DensityDTvalue" value="0.1"/>
    <parameter key="DivCleanKp" value="10" comment="kappa; docs/formulation.md says why 10 rather than the seed's 20"/>
    <parameter key="TimeMax" value="0.06"/>
    <parameter key="TimeOut" value="0.001"/>
  </parameters>
  <geometry>
    <domain min="-0.65 0 -0.05" max="0.75 0 0.6"/>
    <tank min="-0.6 0 0" max="0.7 0 0.6" layers="3" top="open"/>
    <fluid min="0 0 0" max="0.1 0 0.5" velocity="0 0 -5"/>
  </geometry>
</case>
