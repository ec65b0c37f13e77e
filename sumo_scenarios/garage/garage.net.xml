<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 06:42:04 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="garage.nod.xml"/>
        <edge-files value="garage.edg.xml"/>
    </input>

    <output>
        <output-file value="garage.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="3.00,-60.00,52.00,4.00" origBoundary="3.00,-60.00,52.00,4.00" projParameter="!"/>

    <edge id=":garage_door_0" function="internal">
        <lane id=":garage_door_0_0" index="0" speed="4.17" length="3.00" width="3.50" shape="38.50,4.00 41.50,4.00"/>
    </edge>
    <edge id=":street_join_0" function="internal">
        <lane id=":street_join_0_0" index="0" speed="4.08" length="2.82" width="3.50" shape="50.25,4.00 51.02,3.89 51.56,3.56 51.89,3.02 52.00,2.25"/>
    </edge>

    <edge id="garage_aisle" from="aisle_start" to="garage_door" priority="-1" spreadType="center">
        <lane id="garage_aisle_0" index="0" speed="2.78" length="35.50" width="5.00" shape="3.00,4.00 38.50,4.00"/>
    </edge>
    <edge id="garage_exit" from="garage_door" to="street_join" priority="-1" spreadType="center">
        <lane id="garage_exit_0" index="0" speed="5.56" length="8.75" width="3.50" shape="41.50,4.00 50.25,4.00"/>
    </edge>
    <edge id="street" from="street_join" to="street_end" priority="-1" spreadType="center">
        <lane id="street_0" index="0" speed="13.89" length="62.25" width="3.50" shape="52.00,2.25 52.00,-60.00"/>
    </edge>

    <junction id="aisle_start" type="dead_end" x="3.00" y="4.00" incLanes="" intLanes="" shape="3.00,6.50 3.00,1.50"/>
    <junction id="garage_door" type="priority" x="40.00" y="4.00" incLanes="garage_aisle_0" intLanes=":garage_door_0_0" shape="41.50,5.75 41.50,2.25 40.38,2.06 39.62,1.69 39.15,1.56 38.50,1.50 38.50,6.50 39.62,6.31 40.38,5.94 40.85,5.81">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="street_end" type="dead_end" x="52.00" y="-60.00" incLanes="street_0" intLanes="" shape="50.25,-60.00 53.75,-60.00"/>
    <junction id="street_join" type="priority" x="52.00" y="4.00" incLanes="garage_exit_0" intLanes=":street_join_0_0" shape="53.75,2.25 50.25,2.25 50.25,5.75 52.19,5.36 52.88,4.87 53.36,4.19 53.65,3.32">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="garage_aisle" to="garage_exit" fromLane="0" toLane="0" via=":garage_door_0_0" dir="s" state="M"/>
    <connection from="garage_exit" to="street" fromLane="0" toLane="0" via=":street_join_0_0" dir="r" state="M"/>

    <connection from=":garage_door_0" to="garage_exit" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":street_join_0" to="street" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
