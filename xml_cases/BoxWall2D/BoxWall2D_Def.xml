<?xml version="1.0" encoding="UTF-8" ?>
<!-- Paper Fig. 5, second box: a 2D box 0.1 m x 1.0 m (m = 200 kg per metre) leaning on a
     vertical wall, released at rest, falls under gravity (the falling ladder with a thick box).
     No fluid: the DEM path alone. Theory: tools/theory/box_wall.py (same numbers; choices in
     doc/validation.md "DEM validation cases: choices").
     Contact surfaces: floor z = 0 (three layers at z = -0.005, -0.015, -0.025) and wall x = 0
     (three layers at x = -0.005, -0.015, -0.025); pointref (dp/2, 0, dp/2) puts the case
     lattice at odd multiples of dp/2.
     gencase draws the nodes on a box's faces (and up to dp/2 outside), so each box below is the
     box of the particle centres, dp/2 inside the nominal surface: no node is ambiguous.
     Box: drawn in its own frame as [0, w] x [0, h] (w = 0.1, h = 1.0) on the body lattice
     (particles at 0.005..0.095 x 0.005..0.995 of that frame, so the disc surface is the nominal
     box), turned by theta0 = 30 deg from the vertical towards the wall (roty = -30 deg: positive
     roty turns +z towards +x). Its contact surface is the nominal box with the corners rounded
     to dp/2 (discs of radius dp/2 centred dp/2 inside each corner), so placed with its nominal
     bottom-left corner at (h sin theta0, 0) = (0.5, 0) (its top-left corner then at
     (0, h cos 30) on the wall) its corner discs would stand (cos 30 + sin 30 - 1) dp/2 =
     0.00183 m clear of floor and wall and the box would first fall that far. It is moved
     0.00183 m down and left so that both discs touch: frame origin at (0.5 - 0.00183, -0.00183).
     Centroid: (h/2 sin 30 + w/2 cos 30 - 0.00183, h/2 cos 30 + w/2 sin 30 - 0.00183)
     = (0.291471, 0.456183), as tools/theory/box_wall.py initial_state(corner_radius=dp/2).
     Other dp: tools/theory/box_cases.py BoxWall2D DP OUT_Def.xml. -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.0" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01" units_comment="m">
                <pointref x="0.005" y="0" z="0.005" />
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="1.85" y="0" z="1.2" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" comment="floor and wall" />
                    <drawbox comment="floor: three layers below z = 0 (centres x -0.025..1.795, z -0.025..-0.005)">
                        <boxfill>solid</boxfill>
                        <point x="-0.025" y="-1" z="-0.025" />
                        <size x="1.82" y="2" z="0.02" />
                    </drawbox>
                    <drawbox comment="wall: three layers left of x = 0 (centres x -0.025..-0.005, z 0.005..1.095)">
                        <boxfill>solid</boxfill>
                        <point x="-0.025" y="-1" z="0.005" />
                        <size x="0.02" y="2" z="1.09" />
                    </drawbox>
                    <setmkbound mk="1" comment="box" />
                    <move x="0.4981698730" y="0" z="-0.0018301270" comment="bottom-left corner at (h sin 30, 0) moved by -(cos 30 + sin 30 - 1) dp/2 in x and z: the corner discs touch floor and wall" />
                    <rotate ang="-30" x="0" y="1" z="0" comment="roty = -theta0" />
                    <drawbox lattice="body" comment="nominal box [0, 0.1] x [0, 1] in its own frame: the box of the centres, dp/2 inside">
                        <boxfill>solid</boxfill>
                        <point x="0.005" y="-1" z="0.005" />
                        <size x="0.09" y="2" z="0.99" />
                    </drawbox>
                    <matrixreset />
                    <shapeout file="Shapes" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="1" property="block">
                <massbody value="200" units_comment="kg per metre of width" />
                <center x="0.2914711" y="0" z="0.4561826"
                        comment="(h/2 sin 30 + w/2 cos 30, h/2 cos 30 + w/2 sin 30) - 0.00183 (1, 1)" />
                <inertia x="16.8333333" y="16.8333333" z="16.8333333"
                         comment="m (w^2 + h^2) / 12 about y (2D: only y is used)" />
            </floating>
        </floatings>
        <properties>
            <property name="block" comment="stiff but not concrete, to keep the DEM dt reasonable">
                <Young_Modulus value="1e10" units_comment="Pa" />
                <PoissonRatio value="0.3" />
                <Restitution_Coefficient value="0.5" />
                <Kfric value="0.1" />
                <Sfric value="0.1" />
            </property>
            <links>
                <link mkbound="0" property="block" />
            </links>
        </properties>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="RigidAlgorithm" value="2" comment="DEM" />
            <parameter key="DemModel" value="modified" comment="original | modified" />
            <parameter key="TimeMax" value="1.5" comment="the theory lands at 0.582 s" />
            <parameter key="TimeOut" value="0.005" />
            <parameter key="TimeOutExtra" value="0.0005" comment="body history every 0.5 ms: the comparison interpolates it linearly, and at 5 ms the landing (a velocity jump inside one interval) alone gave 5-6 % of error" />
        </parameters>
    </execution>
</case>
