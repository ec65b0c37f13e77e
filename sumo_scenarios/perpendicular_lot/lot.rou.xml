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

    <route id="aisle" edges="aisle"/>

    <!-- Parked cars: one is inserted per step on the aisle, each then takes the
         next free lot of its parkingArea (the listing order of lot.add.xml). -->
    <vehicle id="parked_n0" type="parked_car_large" route="aisle" depart="0.0" departPos="stop">
        <stop parkingArea="north_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_n2" type="parked_car" route="aisle" depart="0.1" departPos="stop">
        <stop parkingArea="north_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_n3" type="parked_car" route="aisle" depart="0.2" departPos="stop">
        <stop parkingArea="north_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_n4" type="parked_car" route="aisle" depart="0.3" departPos="stop">
        <stop parkingArea="north_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_n6" type="parked_car" route="aisle" depart="0.4" departPos="stop">
        <stop parkingArea="north_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_n7" type="parked_car" route="aisle" depart="0.5" departPos="stop">
        <stop parkingArea="north_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_n9" type="parked_car" route="aisle" depart="0.6" departPos="stop">
        <stop parkingArea="north_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_s0" type="parked_car" route="aisle" depart="0.7" departPos="stop">
        <stop parkingArea="south_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_s1" type="parked_car" route="aisle" depart="0.8" departPos="stop">
        <stop parkingArea="south_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_s3" type="parked_car" route="aisle" depart="0.9" departPos="stop">
        <stop parkingArea="south_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_s4" type="parked_car" route="aisle" depart="1.0" departPos="stop">
        <stop parkingArea="south_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_s5" type="parked_car" route="aisle" depart="1.1" departPos="stop">
        <stop parkingArea="south_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_s7" type="parked_car" route="aisle" depart="1.2" departPos="stop">
        <stop parkingArea="south_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_s8" type="parked_car_large" route="aisle" depart="1.3" departPos="stop">
        <stop parkingArea="south_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_s9" type="parked_car" route="aisle" depart="1.4" departPos="stop">
        <stop parkingArea="south_row" parking="true" duration="100000"/>
    </vehicle>

    <!-- The ego, standing on the aisle with its front bumper at x = 24: 9 m before
         the free space n5 (x = 33..35.6), 11.6 m before s6 (x = 35.6..38.2). -->
    <vehicle id="ego" type="ego_car" route="aisle" depart="3.0" departPos="24" departSpeed="0"/>

    <!-- Traffic: a car coming down the aisle 4 s after the ego appeared. -->
    <vehicle id="through_1" type="traffic_car" route="aisle" depart="7.0" departPos="5" departSpeed="0"/>
</routes>
