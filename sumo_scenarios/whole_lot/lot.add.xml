<?xml version="1.0" encoding="UTF-8"?>
<!-- Two rows of 20 perpendicular spaces (2.6 m x 5.3 m), on either side of the aisle, from x = 20 to 72; 6.5 m stay free between the spaces' aisle-side ends.
     A <space> puts a parked car's front bumper at (x, y) with navigation heading 180 - angle: angle 0 = nose south, 180 = nose north.
     SUMO fills the lots in the order they are listed, first free lot first: the spaces taken at the start (one car each, see lot.rou.xml), then the free ones nearest the entrance first.
     Every car stops on the aisle at the parkingArea's end (SUMO 1.15 without its parking maneuver model), level with the first space, and moves into its lot.
     Comments give each lot's index (hypark's space_index) and its space, s<k>/n<k> = k-th space from the west of the south/north row. -->
<additional>
    <parkingArea id="lot" lane="aisle_0" startPos="18" endPos="20" roadsideCapacity="0">
        <space x="26.5" y="-3.25" angle="180" width="2.6" length="5.3"/> <!-- lot 0: space s2 (2), taken at the start -->
        <space x="31.7" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 1: space s4 (4), taken at the start -->
        <space x="34.3" y="-3.25" angle="180" width="2.6" length="5.3"/> <!-- lot 2: space s5 (5), taken at the start -->
        <space x="36.9" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 3: space s6 (6), taken at the start -->
        <space x="49.9" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 4: space s11 (11), taken at the start -->
        <space x="52.5" y="-3.25" angle="180" width="2.6" length="5.3"/> <!-- lot 5: space s12 (12), taken at the start -->
        <space x="55.1" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 6: space s13 (13), taken at the start -->
        <space x="62.9" y="-3.25" angle="180" width="2.6" length="5.3"/> <!-- lot 7: space s16 (16), taken at the start -->
        <space x="65.5" y="-3.25" angle="180" width="2.6" length="5.3"/> <!-- lot 8: space s17 (17), taken at the start -->
        <space x="68.1" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 9: space s18 (18), taken at the start -->
        <space x="21.3" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 10: space n0 (20), taken at the start -->
        <space x="26.5" y="3.25" angle="0" width="2.6" length="5.3"/> <!-- lot 11: space n2 (22), taken at the start -->
        <space x="31.7" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 12: space n4 (24), taken at the start -->
        <space x="36.9" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 13: space n6 (26), taken at the start -->
        <space x="42.1" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 14: space n8 (28), taken at the start -->
        <space x="44.7" y="3.25" angle="0" width="2.6" length="5.3"/> <!-- lot 15: space n9 (29), taken at the start -->
        <space x="47.3" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 16: space n10 (30), taken at the start -->
        <space x="57.7" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 17: space n14 (34), taken at the start -->
        <space x="60.3" y="3.25" angle="0" width="2.6" length="5.3"/> <!-- lot 18: space n15 (35), taken at the start -->
        <space x="68.1" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 19: space n18 (38), taken at the start -->
        <space x="21.3" y="-3.25" angle="180" width="2.6" length="5.3"/> <!-- lot 20: space s0 (0), free at the start -->
        <space x="23.9" y="-3.25" angle="180" width="2.6" length="5.3"/> <!-- lot 21: space s1 (1), free at the start -->
        <space x="23.9" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 22: space n1 (21), free at the start -->
        <space x="29.1" y="-3.25" angle="180" width="2.6" length="5.3"/> <!-- lot 23: space s3 (3), free at the start -->
        <space x="29.1" y="3.25" angle="0" width="2.6" length="5.3"/> <!-- lot 24: space n3 (23), free at the start -->
        <space x="34.3" y="3.25" angle="0" width="2.6" length="5.3"/> <!-- lot 25: space n5 (25), free at the start -->
        <space x="39.5" y="-3.25" angle="180" width="2.6" length="5.3"/> <!-- lot 26: space s7 (7), free at the start -->
        <space x="39.5" y="3.25" angle="0" width="2.6" length="5.3"/> <!-- lot 27: space n7 (27), free at the start -->
        <space x="42.1" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 28: space s8 (8), free at the start -->
        <space x="44.7" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 29: space s9 (9), free at the start -->
        <space x="47.3" y="-3.25" angle="180" width="2.6" length="5.3"/> <!-- lot 30: space s10 (10), free at the start -->
        <space x="49.9" y="3.25" angle="0" width="2.6" length="5.3"/> <!-- lot 31: space n11 (31), free at the start -->
        <space x="52.5" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 32: space n12 (32), free at the start -->
        <space x="55.1" y="3.25" angle="0" width="2.6" length="5.3"/> <!-- lot 33: space n13 (33), free at the start -->
        <space x="57.7" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 34: space s14 (14), free at the start -->
        <space x="60.3" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 35: space s15 (15), free at the start -->
        <space x="62.9" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 36: space n16 (36), free at the start -->
        <space x="65.5" y="3.25" angle="0" width="2.6" length="5.3"/> <!-- lot 37: space n17 (37), free at the start -->
        <space x="70.7" y="-3.25" angle="180" width="2.6" length="5.3"/> <!-- lot 38: space s19 (19), free at the start -->
        <space x="70.7" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 39: space n19 (39), free at the start -->
    </parkingArea>

    <!-- Kerbs (unfilled poly = a wall of lineWidth): behind each row. -->
    <poly id="kerb_south" type="kerb" color="gray" fill="0" lineWidth="0.2" shape="18.5,-8.9 73.5,-8.9"/>
    <poly id="kerb_north" type="kerb" color="gray" fill="0" lineWidth="0.2" shape="18.5,8.9 73.5,8.9"/>

    <!-- Painted lines between the spaces: not obstacles (hypark ignores type parking_marking). -->
    <poly id="mark_s0" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="20,-3.25 20,-8.55"/>
    <poly id="mark_s1" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="22.6,-3.25 22.6,-8.55"/>
    <poly id="mark_s2" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="25.2,-3.25 25.2,-8.55"/>
    <poly id="mark_s3" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="27.8,-3.25 27.8,-8.55"/>
    <poly id="mark_s4" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="30.4,-3.25 30.4,-8.55"/>
    <poly id="mark_s5" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="33,-3.25 33,-8.55"/>
    <poly id="mark_s6" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="35.6,-3.25 35.6,-8.55"/>
    <poly id="mark_s7" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="38.2,-3.25 38.2,-8.55"/>
    <poly id="mark_s8" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="40.8,-3.25 40.8,-8.55"/>
    <poly id="mark_s9" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="43.4,-3.25 43.4,-8.55"/>
    <poly id="mark_s10" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="46,-3.25 46,-8.55"/>
    <poly id="mark_s11" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="48.6,-3.25 48.6,-8.55"/>
    <poly id="mark_s12" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="51.2,-3.25 51.2,-8.55"/>
    <poly id="mark_s13" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="53.8,-3.25 53.8,-8.55"/>
    <poly id="mark_s14" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="56.4,-3.25 56.4,-8.55"/>
    <poly id="mark_s15" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="59,-3.25 59,-8.55"/>
    <poly id="mark_s16" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="61.6,-3.25 61.6,-8.55"/>
    <poly id="mark_s17" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="64.2,-3.25 64.2,-8.55"/>
    <poly id="mark_s18" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="66.8,-3.25 66.8,-8.55"/>
    <poly id="mark_s19" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="69.4,-3.25 69.4,-8.55"/>
    <poly id="mark_s20" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="72,-3.25 72,-8.55"/>
    <poly id="mark_n0" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="20,3.25 20,8.55"/>
    <poly id="mark_n1" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="22.6,3.25 22.6,8.55"/>
    <poly id="mark_n2" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="25.2,3.25 25.2,8.55"/>
    <poly id="mark_n3" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="27.8,3.25 27.8,8.55"/>
    <poly id="mark_n4" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="30.4,3.25 30.4,8.55"/>
    <poly id="mark_n5" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="33,3.25 33,8.55"/>
    <poly id="mark_n6" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="35.6,3.25 35.6,8.55"/>
    <poly id="mark_n7" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="38.2,3.25 38.2,8.55"/>
    <poly id="mark_n8" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="40.8,3.25 40.8,8.55"/>
    <poly id="mark_n9" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="43.4,3.25 43.4,8.55"/>
    <poly id="mark_n10" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="46,3.25 46,8.55"/>
    <poly id="mark_n11" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="48.6,3.25 48.6,8.55"/>
    <poly id="mark_n12" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="51.2,3.25 51.2,8.55"/>
    <poly id="mark_n13" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="53.8,3.25 53.8,8.55"/>
    <poly id="mark_n14" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="56.4,3.25 56.4,8.55"/>
    <poly id="mark_n15" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="59,3.25 59,8.55"/>
    <poly id="mark_n16" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="61.6,3.25 61.6,8.55"/>
    <poly id="mark_n17" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="64.2,3.25 64.2,8.55"/>
    <poly id="mark_n18" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="66.8,3.25 66.8,8.55"/>
    <poly id="mark_n19" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="69.4,3.25 69.4,8.55"/>
    <poly id="mark_n20" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="72,3.25 72,8.55"/>
</additional>
