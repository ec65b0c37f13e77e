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

    <!-- Parked cars: one is inserted per step, each takes the next free lot. -->
    <vehicle id="parked_0" type="parked_car" route="aisle" depart="0.0" departPos="stop">
        <stop parkingArea="angled_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_1" type="parked_car_large" route="aisle" depart="0.1" departPos="stop">
        <stop parkingArea="angled_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_2" type="parked_car" route="aisle" depart="0.2" departPos="stop">
        <stop parkingArea="angled_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_3" type="parked_car" route="aisle" depart="0.3" departPos="stop">
        <stop parkingArea="angled_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_5" type="parked_car" route="aisle" depart="0.4" departPos="stop">
        <stop parkingArea="angled_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_6" type="parked_car" route="aisle" depart="0.5" departPos="stop">
        <stop parkingArea="angled_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_8" type="parked_car" route="aisle" depart="0.6" departPos="stop">
        <stop parkingArea="angled_row" parking="true" duration="100000"/>
    </vehicle>

    <!-- The ego on the aisle, front bumper at x = 21, 9.71 m before the
         aisle-side edge of the free space 4. -->
    <vehicle id="ego" type="ego_car" route="aisle" depart="2.0" departPos="21" departSpeed="0"/>

    <!-- Traffic: a car coming down the aisle behind the ego. -->
    <vehicle id="through_1" type="traffic_car" route="aisle" depart="6.0" departPos="5" departSpeed="0"/>
</routes>
