<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 06:42:05 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="angled.nod.xml"/>
        <edge-files value="angled.edg.xml"/>
    </input>

    <output>
        <output-file value="angled.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,60.00,0.00" origBoundary="0.00,0.00,60.00,0.00" projParameter="!"/>

    <edge id="aisle" from="aisle_w" to="aisle_e" priority="-1" spreadType="center">
        <lane id="aisle_0" index="0" speed="4.17" length="60.00" width="5.50" shape="0.00,0.00 60.00,0.00"/>
    </edge>

    <junction id="aisle_e" type="dead_end" x="60.00" y="0.00" incLanes="aisle_0" intLanes="" shape="60.00,-2.75 60.00,2.75"/>
    <junction id="aisle_w" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,2.75 0.00,-2.75"/>

</net>
