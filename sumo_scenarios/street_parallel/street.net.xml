<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 06:42:06 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="street.nod.xml"/>
        <edge-files value="street.edg.xml"/>
    </input>

    <output>
        <output-file value="street.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,100.00,0.00" origBoundary="0.00,0.00,100.00,0.00" projParameter="!"/>

    <edge id="eastbound" from="street_w" to="street_e" priority="-1">
        <lane id="eastbound_0" index="0" speed="13.89" length="100.00" width="3.20" shape="0.00,-1.60 100.00,-1.60"/>
    </edge>
    <edge id="westbound" from="street_e" to="street_w" priority="-1">
        <lane id="westbound_0" index="0" speed="13.89" length="100.00" width="3.20" shape="100.00,1.60 0.00,1.60"/>
    </edge>

    <junction id="street_e" type="dead_end" x="100.00" y="0.00" incLanes="eastbound_0" intLanes="" shape="100.00,0.00 100.00,-3.20 100.00,0.00"/>
    <junction id="street_w" type="dead_end" x="0.00" y="0.00" incLanes="westbound_0" intLanes="" shape="0.00,0.00 0.00,3.20 0.00,0.00"/>

</net>
