<?xml version="1.0" encoding="UTF-8"?>
<!-- 2D dam break of Lobovsky, Botia-Vera, Castellana, Mas-Soler & Souto-Iglesias, J. Fluids Struct. 48 (2014)
     407-434, the H = 300 mm set-up: a water column 0.600 m long and 0.300 m high against the back wall of a tank
     1.610 m long, dry bed. Their sensor 2 is on the downstream wall at z = 15 mm; the gauge p_s2 reads the fluid
     pressure 7.5 mm in front of it (a Shepard interpolation of the fluid needs fluid all round the point: at the
     wall face its kernel sum is about one half). Reference: the 2.5 %, median and 97.5 % of their repeated
     experiments, tests/data/validation/dambreak2d_Lobovsky2014_H300_sensor2_percentiles_aquagpusph.csv (first
     impact at t sqrt(g/H) = 2.46, median peak 1.87 rho g H at 2.60, i.e. t = 0.455 s).
       shoal run cases/Lobovsky2D.xml -o runs/lobovsky && tools/lobovsky.py runs/lobovsky
     p_s2_wall reads the wall particles' pressure on the sensor's face instead (tools/lobovsky.py --gauge p_s2_wall):
     with mDBC their density is the fluid's, extrapolated to them.
     Walls: DBC by default; option set Boundary=mdbc for mDBC. dp 0.005 m (7,200 fluid particles): about 2 min
     on 2 cores. -->
<case name="Lobovsky2D" dim="2">
  <parameters>
    <parameter key="dp" value="0.005"/>
    <parameter key="hdp" value="1.4142" comment="coefh = 1 in DualSPHysics (h = sqrt(2) dp in 2D)"/>
    <parameter key="coefsound" value="20"/>
    <parameter key="CFLnumber" value="0.2"/>
    <parameter key="StepAlgorithm" value="symplectic"/>
    <parameter key="Visco" value="0.01"/>
    <parameter key="DensityDT" value="fourtakas"/>
    <parameter key="TimeMax" value="0.72" comment="t sqrt(g/H) = 4.1: past the window tools/lobovsky.py averages"/>
    <parameter key="TimeOut" value="0.05"/>
  </parameters>
  <geometry>
    <domain min="-0.05 0 -0.05" max="1.66 0 1.0"/>
    <tank min="0 0 0" max="1.61 0 0.6" layers="3" top="open"/>
    <fluid min="0 0 0" max="0.6 0 0.3"/>
  </geometry>
  <gauges interval="0.0002">
    <pressure name="p_s2" point="1.6025 0 0.015"/>
    <pressure name="p_s2_wall" point="1.61 0 0.015" of="walls" threshold="0.2" comment="the wall particles at the sensor (meaningful with mDBC)"/>
  </gauges>
</case>
