<?xml version="1.0" encoding="UTF-8" ?>
<!-- SPHERIC benchmark test 2 (Kleefsman et al. 2005, MARIN): 3D dam break with a box.
     Matches dambreak's api/presets/cases/spheric-test2.json (docs/three-d.md compares the two).
     Axes: DualSPHysics (x, y, z) = dambreak (x, z across, y up).  z is UP here.
     Lattice: nodes at (k+0.5)*DPV (pointmin=-3.5*DPV), like dambreak's cell-centred lattice.
     Change the spacing only through DPV below (run_case.sh seds it; 0.04 / 0.02 / 0.01). -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="3" comment="Initial density 1:Rhop0, 2:Water column, 3:Max. water height (=hswl) (ignored by GenCase 5.0)" />
            <hswl value="0.55" auto="false" comment="Still water level for speedsystem=sqrt(g*hswl)" units_comment="metres (m)" />
            <gamma value="7" comment="Tait exponent" />
            <speedsystem value="0" auto="true" comment="auto: sqrt(g*hswl)" />
            <coefsound value="14.1421356" comment="sqrt(200): c0=coefsound*sqrt(g*hswl)=sqrt(200*g*0.55)=32.85 m/s" />
            <speedsound value="0" auto="true" comment="auto: coefsound*speedsystem" />
            <hdp value="1.4" comment="h=hdp*dp (=coefh 0.808290 in h=coefh*sqrt(3*dp^2))" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <predefinition>
                <newvarcte DPV="0.02" _rem="particle spacing dp [m]: the only value to change" />
                <newvarcte LT="3.22" WT="1.0" HT="1.0" _rem="tank: length (x), width (y), wall height (z)" />
                <newvarcte LW="1.228" DW="0.55" _rem="water block: length, depth" />
                <newvarcte BX0="2.3955" BX1="2.5565" BY0="0.2985" BY1="0.7015" BH="0.161" _rem="box obstacle" />
                <newvarcte NL="3" _rem="wall layers: ceil(2h/dp)=ceil(2.8)" />
                <newvarcte KT="#round(LT/DPV)" _rem="first node of the x=LT end wall (x=(KT+0.5)*DPV)" />
                <newvarcte NY="#round(WT/DPV)" NH="#round(HT/DPV)" _rem="nodes across, nodes up the walls" />
                <newvarcte NXW="#round(LW/DPV)" NZW="#round(DW/DPV)" _rem="water nodes along x and up (as dambreak's lround)" />
                <newvarcte IB0="#ceil(BX0/DPV-0.5)" IB1="#floor(BX1/DPV-0.5)" _rem="box: nodes whose centre lies inside" />
                <newvarcte JB0="#ceil(BY0/DPV-0.5)" JB1="#floor(BY1/DPV-0.5)" KB1="#floor(BH/DPV-0.5)" />
            </predefinition>
            <definition dp="#DPV" units_comment="metres (m)">
                <pointmin x="#-(NL+0.5)*DPV" y="#-(NL+0.5)*DPV" z="#-(NL+0.5)*DPV" />
                <pointmax x="#(KT+NL+1)*DPV" y="#(NY+NL+1)*DPV" z="#(NH+1)*DPV" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- Tank (mkbound 0): a solid NL-layer shell (floor, 2 end walls, 2 side walls), open top. -->
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="#-(NL-0.5)*DPV" y="#-(NL-0.5)*DPV" z="#-(NL-0.5)*DPV" />
                        <size x="#(KT+2*NL-1)*DPV" y="#(NY+2*NL-1)*DPV" z="#(NH+NL-1)*DPV" />
                    </drawbox>
                    <setmkvoid />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="#0.5*DPV" y="#0.5*DPV" z="#0.5*DPV" />
                        <size x="#(KT-1)*DPV" y="#(NY-1)*DPV" z="#(NH+5)*DPV" />
                    </drawbox>
                    <shapeout file="Tank" />
                    <!-- Box obstacle (mkbound 1), solid, standing on the floor. -->
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="#(IB0+0.5)*DPV" y="#(JB0+0.5)*DPV" z="#0.5*DPV" />
                        <size x="#(IB1-IB0)*DPV" y="#(JB1-JB0)*DPV" z="#KB1*DPV" />
                    </drawbox>
                    <shapeout file="Box" />
                    <!-- Water (mkfluid 0): x in [0,1.228], full width, depth 0.55, at rest. -->
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="#0.5*DPV" y="#0.5*DPV" z="#0.5*DPV" />
                        <size x="#(NXW-1)*DPV" y="#(NY-1)*DPV" z="#(NZW-1)*DPV" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <special>
            <gauges>
                <default>
                    <savevtkpart value="false" />
                    <computedt value="0.01" comment="Time between measurements" units_comment="s" />
                    <output value="true" comment="Creates CSV files" />
                    <outputdt value="0.01" units_comment="s" />
                </default>
                <!-- Water heights on vertical lines at y (across) = 0.5, from the floor to the wall top. -->
                <swl name="H1">
                    <pointdp coefdp="0.5" />
                    <point0 x="2.724" y="0.5" z="0" />
                    <point2 x="2.724" y="0.5" z="1.0" />
                </swl>
                <swl name="H2">
                    <pointdp coefdp="0.5" />
                    <point0 x="2.228" y="0.5" z="0" />
                    <point2 x="2.228" y="0.5" z="1.0" />
                </swl>
                <swl name="H3">
                    <pointdp coefdp="0.5" />
                    <point0 x="1.732" y="0.5" z="0" />
                    <point2 x="1.732" y="0.5" z="1.0" />
                </swl>
                <swl name="H4">
                    <pointdp coefdp="0.5" />
                    <point0 x="0.582" y="0.5" z="0" />
                    <point2 x="0.582" y="0.5" z="1.0" />
                </swl>
                <!-- P1 (z=0.021) and P3 (z=0.101) on the box's upstream face x=2.3955, y=0.529,
                     read 2h = 2.8*dp upstream in the water: x = 2.3955-2.8*dp (0.04: 2.2835, 0.02: 2.3395, 0.01: 2.3675).
                     Shepard-corrected density and velocity; p = B*((rhop/rho0)^7-1), B = rho0*c0^2/7. -->
                <mesh name="P1P3">
                    <point x="2.3395" y="0.529" z="0.021" comment="x=2.3955-2.8*dp (DualSPHysics does not evaluate #expressions here; run_case.sh seds it)" />
                    <vec1 x="0" y="0" z="0" />
                    <vec2 x="0" y="0" z="0" />
                    <vec3 x="0" y="0" z="1" />
                    <size3 length="0.08" distpt="0.08" />
                    <computedt value="0.001" comment="1 kHz, as the pressure records" units_comment="s" />
                    <outputdt value="0.001" units_comment="s" />
                    <outputdata value="vel,rhop" />
                    <outputfmt value="csv" />
                    <output value="true" />
                </mesh>
            </gauges>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" />
            <parameter key="Boundary" value="1" comment="1:DBC" />
            <parameter key="StepAlgorithm" value="2" comment="2:Symplectic" />
            <parameter key="Kernel" value="2" comment="2:Wendland" />
            <parameter key="ViscoTreatment" value="1" comment="1:Artificial" />
            <parameter key="Visco" value="0.1" comment="alpha" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="2" comment="2:Fourtakas" />
            <parameter key="DensityDTvalue" value="0.1" comment="delta" />
            <parameter key="Shifting" value="0" comment="none" />
            <parameter key="RigidAlgorithm" value="1" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtFixed" value="0" />
            <parameter key="DtFixedFile" value="NONE" />
            <parameter key="DtAllParticles" value="0" />
            <parameter key="TimeMax" value="6.0" comment="run_case.sh seds it" units_comment="seconds" />
            <parameter key="TimeOut" value="0.1" comment="particle output interval (run_case.sh seds it)" units_comment="seconds" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <parameter key="WrnPartsOut" value="1" />
            <parameter key="MinFluidStop" value="0" />
            <simulationdomain comment="Default: limits of the particles; z up to 1.6 m for splashes above the walls">
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="1.6" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
