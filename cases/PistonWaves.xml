<?xml version="1.0" encoding="UTF-8"?>
<!-- Regular waves from a piston wavemaker: the DualSPHysics 09_WavesPiston "damping" set-up.
     2D flume, still-water depth d = 0.66 m, flat bottom, vertical end wall at x = 15.5 m, damping zone
     x = 11 .. 15.5 m (+1 m overlimit, redumax 10). Piston at x = 0: H = 0.15 m, T = 2 s, second order
     (Madsen 1971), ramp over 1 period. L = 4.52 m, kd = 0.917, stroke S0 = 0.166 m, H L^2/d^3 = 10.7
     (inside Madsen's limit 26.3). Theory: ../shared/validation/theory/piston_wavemaker_theory.md.
     Default dp = 0.03 m (H/dp = 5, about 13,000 particles). The seed's study uses option set dp=0.015 (H/dp 10)
     and dp=0.0075 (H/dp 20), with h/dp = 2.0 (option set hdp=2.0). tools/waves.py compares the gauges with
     second-order Stokes theory. -->
<case name="PistonWaves" dim="2">
  <parameters>
    <parameter key="dp" value="0.03"/>
    <parameter key="hdp" value="1.7" comment="DualSPHysics coefh = 1.2 in 2D"/>
    <parameter key="coefsound" value="20"/>
    <parameter key="StepAlgorithm" value="verlet" comment="half the cost of symplectic (one interaction a step); DualSPHysics' example uses symplectic: option set StepAlgorithm=symplectic"/>
    <parameter key="Kernel" value="wendland"/>
    <parameter key="ViscoTreatment" value="artificial"/>
    <parameter key="Visco" value="0.01"/>
    <parameter key="ViscoBoundFactor" value="0"/>
    <parameter key="DensityDT" value="fourtakas"/>
    <parameter key="DensityDTvalue" value="0.1"/>
    <parameter key="CFLnumber" value="0.2"/>
    <parameter key="TimeMax" value="30"/>
    <parameter key="TimeOut" value="0.5"/>
  </parameters>
  <motions>
    <piston name="paddle" height="0.15" period="2" depth="0.66" order="2" phase="0" ramp="1" direction="1 0 0"/>
  </motions>
  <geometry>
    <domain min="-1 -0.5" max="16.5 2"/>
    <tank min="-0.5 0" max="15.5 1.0" layers="3"/>
    <solid min="-0.09 0" max="0 1.0" motion="paddle" comment="the piston, 3 particles thick at dp = 0.03"/>
    <fluid min="0 0" max="15.5 0.66"/>
  </geometry>
  <damping>
    <zone limitmin="11 0" limitmax="15.5 0" overlimit="1" redumax="10"/>
  </damping>
  <gauges interval="0.02">
    <elevation name="eta_x2" x="2" zmin="0.4" zmax="1.0"/>
    <elevation name="eta_x5" x="5" zmin="0.4" zmax="1.0"/>
    <elevation name="eta_x6" x="6" zmin="0.4" zmax="1.0"/>
    <elevation name="eta_x6.5" x="6.5" zmin="0.4" zmax="1.0"/>
    <elevation name="eta_x7" x="7" zmin="0.4" zmax="1.0"/>
    <elevation name="eta_x10" x="10" zmin="0.4" zmax="1.0"/>
    <velocity name="vel_x6_z0.4" point="6 0.4"/>
  </gauges>
</case>
