<?xml version="1.0" encoding="UTF-8" ?>
<!-- gencase speed benchmark: a 3D box of water of 216^3 = 10,077,696 particles in a one-layer tank.
     Run by tools/bench_gencase.sh. -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <coefh value="1.0" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.005">
                <pointref x="0" y="0" z="0" />
                <pointmin x="-0.01" y="-0.01" z="-0.01" />
                <pointmax x="1.1" y="1.1" z="1.1" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.005" y="0.005" z="0.005" />
                        <size x="1.075" y="1.075" z="1.075" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right | front | back</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="1.085" y="1.085" z="1.085" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="Visco" value="0.02" />
            <parameter key="TimeMax" value="1" />
            <parameter key="TimeOut" value="0.1" />
        </parameters>
    </execution>
</case>
