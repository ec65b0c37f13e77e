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

    <route id="in_garage" edges="garage_aisle"/>

    <!-- The ego starts parked in space 4 (nose to the wall, both neighbours
         taken): it departs first, so it gets lot 0. Its stop would end after 20 s;
         hypark takes over before that. Its route goes on out of the garage and
         down the street, so once handed back SUMO's driver takes it to the end. -->
    <vehicle id="ego" type="ego_car" depart="0.0" departPos="stop">
        <route edges="garage_aisle garage_exit street"/>
        <stop parkingArea="garage_row" parking="true" duration="20"/>
    </vehicle>

    <!-- Parked cars: one is inserted per step, each takes the next free lot. -->
    <vehicle id="parked_3" type="parked_car" route="in_garage" depart="0.1" departPos="stop">
        <stop parkingArea="garage_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_5" type="parked_car" route="in_garage" depart="0.2" departPos="stop">
        <stop parkingArea="garage_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_0" type="parked_car_large" route="in_garage" depart="0.3" departPos="stop">
        <stop parkingArea="garage_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_1" type="parked_car" route="in_garage" depart="0.4" departPos="stop">
        <stop parkingArea="garage_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_7" type="parked_car" route="in_garage" depart="0.5" departPos="stop">
        <stop parkingArea="garage_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_9" type="parked_car" route="in_garage" depart="0.6" departPos="stop">
        <stop parkingArea="garage_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_10" type="parked_car" route="in_garage" depart="0.7" departPos="stop">
        <stop parkingArea="garage_row" parking="true" duration="100000"/>
    </vehicle>
</routes>
