<?xml version="1.0" encoding="UTF-8"?>
<!-- Departures are in time order (libsumo drops vehicles that are not). -->
<routes>
    <!-- The ego: a mid-size car. The hypark.* params give the planner its
         kinematics (wheelbase and overhangs in m, max steering angle in deg). -->
    <vType id="ego_car" length="4.689" width="1.942" minGap="1.0" color="0,160,255">
        <param key="hypark.wheelbase" value="2.8"/>
        <param key="hypark.frontOverhang" value="0.96"/>
        <param key="hypark.rearOverhang" value="0.929"/>
        <param key="hypark.maxSteerAngle" value="43"/>
    </vType>
    <vType id="parked_car" length="4.5" width="1.8" color="160,160,160"/>
    <vType id="parked_car_large" length="4.8" width="1.9" color="120,120,120"/>
    <vType id="traffic_car" length="4.5" width="1.8" color="255,200,0"/>

    <route id="eastbound" edges="eastbound"/>
    <route id="westbound" edges="westbound"/>

    <!-- Passing traffic on the other lane, all the time. -->
    <flow id="westbound_traffic" type="traffic_car" route="westbound" begin="0" end="300" period="10" departSpeed="max"/>

    <!-- Parked cars. SUMO always gives a car the first free lot, so the cars
         take lots 0, 1, 2 in departure order; gap_keeper holds lot 1 only
         until lot 2 is taken, then leaves (its stop is 1 s) and drives off
         east, which opens the gap between parked_0 and parked_2. -->
    <vehicle id="parked_0" type="parked_car" route="eastbound" depart="0.0" departPos="stop">
        <stop parkingArea="kerb_lots" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="gap_keeper" type="traffic_car" route="eastbound" depart="0.1" departPos="stop">
        <stop parkingArea="kerb_lots" parking="true" duration="1"/>
    </vehicle>
    <vehicle id="parked_2" type="parked_car_large" route="eastbound" depart="0.2" departPos="stop">
        <stop parkingArea="kerb_lots" parking="true" duration="100000"/>
    </vehicle>

    <!-- The ego on the eastbound lane, its front bumper 13 m before the gap
         (lot 1 spans lane positions 47..54). -->
    <vehicle id="ego" type="ego_car" route="eastbound" depart="10.0" departPos="34" departSpeed="0"/>

    <!-- A few eastbound cars later on: they come up behind the ego. -->
    <vehicle id="eastbound_1" type="traffic_car" route="eastbound" depart="45.0" departSpeed="max"/>
    <vehicle id="eastbound_2" type="traffic_car" route="eastbound" depart="60.0" departSpeed="max"/>
</routes>
