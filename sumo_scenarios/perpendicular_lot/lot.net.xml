<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 06:41:56 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="lot.nod.xml"/>
        <edge-files value="lot.edg.xml"/>
    </input>

    <output>
        <output-file value="lot.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,70.00,0.00" origBoundary="0.00,0.00,70.00,0.00" projParameter="!"/>

    <edge id="aisle" from="aisle_w" to="aisle_e" priority="-1" spreadType="center">
        <lane id="aisle_0" index="0" speed="5.56" length="70.00" width="6.00" shape="0.00,0.00 70.00,0.00"/>
    </edge>

    <junction id="aisle_e" type="dead_end" x="70.00" y="0.00" incLanes="aisle_0" intLanes="" shape="70.00,-3.00 70.00,3.00"/>
    <junction id="aisle_w" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,3.00 0.00,-3.00"/>

</net>
