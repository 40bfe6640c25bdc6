<?xml version="1.0" encoding="UTF-8"?>
<!-- Still water in a 2D tank 1 m long, water 0.5 m deep, initialised hydrostatically.
     Reference: p = rho0 g (H - z) (Adami, Hu & Adams 2012, J. Comput. Phys. 231:7057, hydrostatic tank;
     ../shared/validation/theory/hydrostatic_tank.md). Fourtakas density diffusion keeps the
     hydrostatic density profile (the Molteni term would erode it). -->
<case name="StillWater2D" dim="2">
  <parameters>
    <parameter key="dp" value="0.01"/>
    <parameter key="hdp" value="2.0" comment="at h/dp 1.5-1.7 the square lattice reorganises after ~1 s (velocity noise grows to 1e-2 m/s); 2.0 keeps it"/>
    <parameter key="coefsound" value="20"/>
    <parameter key="StepAlgorithm" value="symplectic"/>
    <parameter key="Visco" value="0.01"/>
    <parameter key="DensityDT" value="fourtakas"/>
    <parameter key="TimeMax" value="2.0"/>
    <parameter key="TimeOut" value="0.05"/>
  </parameters>
  <geometry>
    <domain min="-0.1 0 -0.1" max="1.1 0 1.0"/>
    <tank min="0 0 0" max="1 0 0.8" layers="3"/>
    <fluid min="0 0 0" max="1 0 0.5"/>
  </geometry>
</case>
