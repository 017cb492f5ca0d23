<?xml version="1.0" encoding="UTF-8" ?>
<!-- expect: line=32; text=overlap -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <coefh value="1.0" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02">
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="1.1" y="0" z="1.1" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="0.3" y="2" z="0.3" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="1" />
                    </drawbox>
                    <setmkbound mk="5" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.5" y="-1" z="-0.04" />
                        <size x="0.1" y="2" z="0.1" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="5">
                <massbody value="10" />
            </floating>
        </floatings>
    </casedef>
    <execution>
        <parameters>
            <parameter key="Visco" value="0.02" />
            <parameter key="TimeMax" value="1.0" />
            <parameter key="TimeOut" value="0.01" />
        </parameters>
    </execution>
</case>
