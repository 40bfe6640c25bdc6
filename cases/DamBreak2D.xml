<?xml version="1.0" encoding="UTF-8"?>
<!-- 2D dam break, the DualSPHysics 2D validation set-up (Koshizuka & Oka 1996 / Martin & Moyce 1952
     geometry with n^2 = 2): a water column 1 m wide x 2 m high at x = 0..1 m in a tank 4 m long and
     3 m high. Reference data: ../shared/validation/dambreak2d_surge_front_*.csv (front Z = x/a against
     T = t sqrt(2g/a), a = 1 m).
     Default dp = 0.02 m (5,000 fluid particles) so that it runs in about a minute on 2 cores;
     option set dp=0.01 gives the peer's 20,000-particle resolution. Walls are 3 layers of DBC particles
     (support 2h = 2.83 dp needs them: with one layer particles leak through the wall). -->
<case name="DamBreak2D" dim="2">
  <parameters>
    <parameter key="dp" value="0.02"/>
    <parameter key="hdp" value="1.4142" comment="coefh = 1 in DualSPHysics (h = sqrt(2) dp in 2D)"/>
    <parameter key="rho0" value="1000"/>
    <parameter key="gamma" value="7"/>
    <parameter key="coefsound" value="20"/>
    <parameter key="gravity" value="0 0 -9.81"/>
    <parameter key="CFLnumber" value="0.2"/>
    <parameter key="StepAlgorithm" value="verlet"/>
    <parameter key="Kernel" value="wendland"/>
    <parameter key="ViscoTreatment" value="artificial"/>
    <parameter key="Visco" value="0.02"/>
    <parameter key="ViscoBoundFactor" value="1"/>
    <parameter key="DensityDT" value="fourtakas"/>
    <parameter key="DensityDTvalue" value="0.1"/>
    <parameter key="TimeMax" value="2.0"/>
    <parameter key="TimeOut" value="0.02"/>
  </parameters>
  <geometry>
    <domain min="-0.1 0 -0.1" max="4.1 0 3.5"/>
    <tank min="0 0 0" max="4 0 3" layers="3" top="open"/>
    <fluid min="0 0 0" max="1 0 2"/>
  </geometry>
</case>
