<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated parking lot perpendicular_r2_s20_occ0.50_whole_lot_arr120_sim1200_stay600_t60_seed1: every car parks in the parkingArea "lot" (hypark's whole-lot mode drives them in and out).
     20 cars stand in their spaces from the start (park_*, inserted one per step, each into the next lot), 35 arrive from the entrance (arr_*, 120 per hour, Poisson), 30 leave during the 1200 s; the others stand to the end.
     Departures are in time order (libsumo drops vehicles that are not). -->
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

    <route id="from_space" edges="aisle exit"/>
    <route id="through_lot" edges="entry aisle exit"/>

    <vehicle id="park_000" type="ego_car" route="from_space" depart="0.0" departPos="stop"> <!-- in space s2, stays 63.7 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="63.7"/>
    </vehicle>
    <vehicle id="park_001" type="ego_car" route="from_space" depart="0.1" departPos="stop"> <!-- in space s4, stays 854.2 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="854.2"/>
    </vehicle>
    <vehicle id="park_002" type="ego_car" route="from_space" depart="0.2" departPos="stop"> <!-- in space s5, stays 890.4 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="890.4"/>
    </vehicle>
    <vehicle id="park_003" type="ego_car" route="from_space" depart="0.3" departPos="stop"> <!-- in space s6, stays 660.9 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="660.9"/>
    </vehicle>
    <vehicle id="park_004" type="ego_car" route="from_space" depart="0.4" departPos="stop"> <!-- in space s11, stays 558.4 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="558.4"/>
    </vehicle>
    <vehicle id="park_005" type="ego_car" route="from_space" depart="0.5" departPos="stop"> <!-- in space s12, stays 732.8 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="732.8"/>
    </vehicle>
    <vehicle id="park_006" type="ego_car" route="from_space" depart="0.6" departPos="stop"> <!-- in space s13, stays 842.9 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="842.9"/>
    </vehicle>
    <vehicle id="park_007" type="ego_car" route="from_space" depart="0.7" departPos="stop"> <!-- in space s16, stays 120.5 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="120.5"/>
    </vehicle>
    <vehicle id="park_008" type="ego_car" route="from_space" depart="0.8" departPos="stop"> <!-- in space s17, stays 447.5 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="447.5"/>
    </vehicle>
    <vehicle id="park_009" type="ego_car" route="from_space" depart="0.9" departPos="stop"> <!-- in space s18, stays 61.7 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="61.7"/>
    </vehicle>
    <vehicle id="park_010" type="ego_car" route="from_space" depart="1.0" departPos="stop"> <!-- in space n0, stays 129.8 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="129.8"/>
    </vehicle>
    <vehicle id="park_011" type="ego_car" route="from_space" depart="1.1" departPos="stop"> <!-- in space n2, stays 810.2 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="810.2"/>
    </vehicle>
    <vehicle id="park_012" type="ego_car" route="from_space" depart="1.2" departPos="stop"> <!-- in space n4, stays 106 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="106"/>
    </vehicle>
    <vehicle id="park_013" type="ego_car" route="from_space" depart="1.3" departPos="stop"> <!-- in space n6, stays 515.6 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="515.6"/>
    </vehicle>
    <vehicle id="park_014" type="ego_car" route="from_space" depart="1.4" departPos="stop"> <!-- in space n8, stays 91.9 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="91.9"/>
    </vehicle>
    <vehicle id="park_015" type="ego_car" route="from_space" depart="1.5" departPos="stop"> <!-- in space n9, stays 529.6 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="529.6"/>
    </vehicle>
    <vehicle id="park_016" type="ego_car" route="from_space" depart="1.6" departPos="stop"> <!-- in space n10, stays 788.9 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="788.9"/>
    </vehicle>
    <vehicle id="park_017" type="ego_car" route="from_space" depart="1.7" departPos="stop"> <!-- in space n14, stays 138.8 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="138.8"/>
    </vehicle>
    <vehicle id="park_018" type="ego_car" route="from_space" depart="1.8" departPos="stop"> <!-- in space n15, stays 653.4 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="653.4"/>
    </vehicle>
    <vehicle id="park_019" type="ego_car" route="from_space" depart="1.9" departPos="stop"> <!-- in space n18, stays 53.5 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="53.5"/>
    </vehicle>
    <!-- Traffic through the lot: 60 vehicles per hour, one every 60 s, from the entrance down the aisle to the exit. -->
    <flow id="traffic" type="traffic_car" begin="26.5" end="1260" vehsPerHour="60" departSpeed="max">
        <route edges="entry aisle exit"/>
    </flow>
    <vehicle id="arr_000" type="ego_car" route="through_lot" depart="28.7" departSpeed="max"> <!-- stays 430.8 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="430.8"/>
    </vehicle>
    <vehicle id="arr_001" type="ego_car" route="through_lot" depart="36.8" departSpeed="max"> <!-- stays 440.1 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="440.1"/>
    </vehicle>
    <vehicle id="arr_002" type="ego_car" route="through_lot" depart="111.3" departSpeed="max"> <!-- stays 533 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="533"/>
    </vehicle>
    <vehicle id="arr_003" type="ego_car" route="through_lot" depart="111.7" departSpeed="max"> <!-- stays 611.4 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="611.4"/>
    </vehicle>
    <vehicle id="arr_004" type="ego_car" route="through_lot" depart="154.2" departSpeed="max"> <!-- stays to the end (drawn 871.7 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_005" type="ego_car" route="through_lot" depart="213.4" departSpeed="max"> <!-- stays to the end (drawn 897.5 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_006" type="ego_car" route="through_lot" depart="217.8" departSpeed="max"> <!-- stays 771 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="771"/>
    </vehicle>
    <vehicle id="arr_007" type="ego_car" route="through_lot" depart="229.9" departSpeed="max"> <!-- stays 307.8 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="307.8"/>
    </vehicle>
    <vehicle id="arr_008" type="ego_car" route="through_lot" depart="264.8" departSpeed="max"> <!-- stays 515.2 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="515.2"/>
    </vehicle>
    <vehicle id="arr_009" type="ego_car" route="through_lot" depart="269.1" departSpeed="max"> <!-- stays 414.4 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="414.4"/>
    </vehicle>
    <vehicle id="arr_010" type="ego_car" route="through_lot" depart="310.1" departSpeed="max"> <!-- stays to the end (drawn 769.7 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_011" type="ego_car" route="through_lot" depart="363.6" departSpeed="max"> <!-- stays to the end (drawn 806.3 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_012" type="ego_car" route="through_lot" depart="386.2" departSpeed="max"> <!-- stays to the end (drawn 753.6 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_013" type="ego_car" route="through_lot" depart="399.3" departSpeed="max"> <!-- stays 304.5 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="304.5"/>
    </vehicle>
    <vehicle id="arr_014" type="ego_car" route="through_lot" depart="525.5" departSpeed="max"> <!-- stays 336 s, then drives to the exit -->
        <stop parkingArea="lot" parking="true" duration="336"/>
    </vehicle>
    <vehicle id="arr_015" type="ego_car" route="through_lot" depart="607.8" departSpeed="max"> <!-- stays to the end (drawn 646.6 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_016" type="ego_car" route="through_lot" depart="648.0" departSpeed="max"> <!-- stays to the end (drawn 788.1 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_017" type="ego_car" route="through_lot" depart="667.0" departSpeed="max"> <!-- stays to the end (drawn 668.7 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_018" type="ego_car" route="through_lot" depart="709.0" departSpeed="max"> <!-- stays to the end (drawn 496.4 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_019" type="ego_car" route="through_lot" depart="722.1" departSpeed="max"> <!-- stays to the end (drawn 524.5 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_020" type="ego_car" route="through_lot" depart="731.5" departSpeed="max"> <!-- stays to the end (drawn 485.4 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_021" type="ego_car" route="through_lot" depart="770.5" departSpeed="max"> <!-- stays to the end (drawn 372.3 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_022" type="ego_car" route="through_lot" depart="839.1" departSpeed="max"> <!-- stays to the end (drawn 402.4 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_023" type="ego_car" route="through_lot" depart="864.7" departSpeed="max"> <!-- stays to the end (drawn 510.9 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_024" type="ego_car" route="through_lot" depart="875.7" departSpeed="max"> <!-- stays to the end (drawn 570.5 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_025" type="ego_car" route="through_lot" depart="901.8" departSpeed="max"> <!-- stays to the end (drawn 636.3 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_026" type="ego_car" route="through_lot" depart="920.6" departSpeed="max"> <!-- stays to the end (drawn 397.7 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_027" type="ego_car" route="through_lot" depart="953.8" departSpeed="max"> <!-- stays to the end (drawn 614.8 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_028" type="ego_car" route="through_lot" depart="958.1" departSpeed="max"> <!-- stays to the end (drawn 759.3 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_029" type="ego_car" route="through_lot" depart="968.7" departSpeed="max"> <!-- stays to the end (drawn 411.1 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_030" type="ego_car" route="through_lot" depart="986.8" departSpeed="max"> <!-- stays to the end (drawn 568.4 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_031" type="ego_car" route="through_lot" depart="991.8" departSpeed="max"> <!-- stays to the end (drawn 445.3 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_032" type="ego_car" route="through_lot" depart="1007.4" departSpeed="max"> <!-- stays to the end (drawn 421.9 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_033" type="ego_car" route="through_lot" depart="1016.2" departSpeed="max"> <!-- stays to the end (drawn 634 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_034" type="ego_car" route="through_lot" depart="1065.1" departSpeed="max"> <!-- stays to the end (drawn 670.4 s) -->
        <stop parkingArea="lot" parking="true" duration="100000"/>
    </vehicle>
</routes>
