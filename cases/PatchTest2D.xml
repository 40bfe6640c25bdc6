<?xml version="1.0" encoding="UTF-8"?>
<!-- Patch test of divergence cleaning (Fourtakas et al. 2025, as the seed shows it): a rectangular patch of
     fluid, length L = 2H along x and height H = 1 m, moving down at U = 1 m/s onto a rigid floor, without
     gravity. Its lower row touches the floor at t = 0, so t is the time after impact. The impact sends a
     pressure wave of about rho0 c0 U up through the patch; in weakly-compressible SPH it rings back and forth
     (period ~ 4 H / c0 = 0.2 s) while the patch spreads along the floor. c0 = 20 m/s gives the paper's
     Mach number U/c0 = 0.05. Look at the pressure at t = 0.15, 0.75 and 1 s.
     Default dp = 0.04 (L/dx = 50, 1,250 fluid particles) so that it runs in seconds; the paper's L/dx = 200 is
     option set dp=0.01 (20,000 particles). Compare option set DivCleanKp=0 (off) with the default DivCleanKp=10. -->
<case name="PatchTest2D" dim="2">
  <parameters>
    <parameter key="dp" value="0.04"/>
    <parameter key="hdp" value="1.5"/>
    <parameter key="rho0" value="1000"/>
    <parameter key="gamma" value="7"/>
    <parameter key="speedsound" value="20" comment="U / c0 = 0.05"/>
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
    <parameter key="TimeMax" value="1"/>
    <parameter key="TimeOut" value="0.01"/>
  </parameters>
  <geometry>
    <domain min="-4.5 0 -0.5" max="6.5 0 2"/>
    <tank min="-4 0 0" max="6 0 2" layers="3" top="open"/>
    <fluid min="0 0 0" max="2 0 1" velocity="0 0 -1"/>
  </geometry>
</case>
