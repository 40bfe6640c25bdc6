<?xml version="1.0" encoding="UTF-8"?>
<!-- 2D Taylor-Green vortex, Re = 100 (the PySPH / Adami et al. 2013 set-up; theory and decay table in
     ../shared/validation/theory/taylor_green_vortex.md): the unit square [0, 1]^2 in the x-z plane,
     periodic on both axes, U = 1, rho0 = 1, nu = U L / Re = 0.01, c0 = 10 U (Mach 0.1), no gravity.
     u = -U cos(2 pi x) sin(2 pi z), w = U sin(2 pi x) cos(2 pi z); density from the exact pressure.
     Exact decay: |u|max = exp(-8 pi^2 nu t), kinetic energy E/E0 = exp(-16 pi^2 nu t) (0.2062 at t = 1).
     Default dp = 0.02 (50 x 50 = 2,500 particles, nx = 50 as PySPH), h/dp = 1.5; option set dp=0.01 for nx = 100.
     Shifting: Lind's form (dx = A h^2 grad C, A = -0.5) with walls counted (there are none). Without it the
     lattice tears at the four hyperbolic stagnation points and the energy decays 4x too fast by t = 1
     (docs/validation.md); Skillen's form (A h |u| dt) is weakest exactly there, where |u| = 0. -->
<case name="TaylorGreen2D" dim="2">
  <parameters>
    <parameter key="dp" value="0.02"/>
    <parameter key="hdp" value="1.5"/>
    <parameter key="rho0" value="1"/>
    <parameter key="gamma" value="7"/>
    <parameter key="speedsound" value="10" comment="10 U"/>
    <parameter key="gravity" value="0 0 0"/>
    <parameter key="rhopgradient" value="uniform" comment="the field sets the density from the exact pressure"/>
    <parameter key="CFLnumber" value="0.2"/>
    <parameter key="StepAlgorithm" value="symplectic"/>
    <parameter key="Kernel" value="wendland"/>
    <parameter key="ViscoTreatment" value="laminar"/>
    <parameter key="Visco" value="0.01" comment="nu = U L / Re"/>
    <parameter key="DensityDT" value="none"/>
    <parameter key="Shifting" value="full"/>
    <parameter key="ShiftForm" value="lind"/>
    <parameter key="ShiftCoef" value="-0.5"/>
    <parameter key="RhopOutMin" value="0.8"/>
    <parameter key="RhopOutMax" value="1.2"/>
    <parameter key="TimeMax" value="1"/>
    <parameter key="TimeOut" value="0.05"/>
  </parameters>
  <geometry>
    <domain min="0 0 0" max="1 0 1" periodic="x z"/>
    <fluid min="0 0 0" max="1 0 1" field="taylorgreen" amplitude="1"/>
  </geometry>
</case>
