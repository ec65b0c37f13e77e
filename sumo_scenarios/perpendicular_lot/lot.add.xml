<?xml version="1.0" encoding="UTF-8"?>
<!-- Two rows of ten perpendicular spaces (2.6 m x 5.3 m) on either side of the
     aisle, spaces west to east from x = 20 to 46. Rows start 3.25 m
     from the lane centre, so 6.5 m stay free between the rows.
     A <space> puts a parked car's front bumper at (x, y) with navigation
     heading 180 - angle: angle 0 = nose south, angle 180 = nose north.
     SUMO fills the lots in the order they are listed, first free lot first:
     the occupied spaces are listed first (one parked car each, see lot.rou.xml),
     the free ones last. Comments give each lot's index (hypark's space_index)
     and its space, s<k>/n<k> = k-th space from the west. -->
<additional>
    <parkingArea id="north_row" lane="aisle_0" startPos="19" endPos="47" roadsideCapacity="0">
        <space x="21.3" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 0: space n0, occupied -->
        <space x="26.5" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 1: space n2, occupied -->
        <space x="29.1" y="3.25" angle="0" width="2.6" length="5.3"/> <!-- lot 2: space n3, occupied -->
        <space x="31.7" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 3: space n4, occupied -->
        <space x="36.9" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 4: space n6, occupied -->
        <space x="39.5" y="3.25" angle="0" width="2.6" length="5.3"/> <!-- lot 5: space n7, occupied -->
        <space x="44.7" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 6: space n9, occupied -->
        <space x="34.3" y="3.25" angle="0" width="2.6" length="5.3"/> <!-- lot 7: space n5, free -->
        <space x="23.9" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 8: space n1, free -->
        <space x="42.1" y="8.55" angle="180" width="2.6" length="5.3"/> <!-- lot 9: space n8, free -->
    </parkingArea>
    <parkingArea id="south_row" lane="aisle_0" startPos="19" endPos="47" roadsideCapacity="0">
        <space x="21.3" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 0: space s0, occupied -->
        <space x="23.9" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 1: space s1, occupied -->
        <space x="29.1" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 2: space s3, occupied -->
        <space x="31.7" y="-3.25" angle="180" width="2.6" length="5.3"/> <!-- lot 3: space s4, occupied -->
        <space x="34.3" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 4: space s5, occupied -->
        <space x="39.5" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 5: space s7, occupied -->
        <space x="42.1" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 6: space s8, occupied -->
        <space x="44.7" y="-3.25" angle="180" width="2.6" length="5.3"/> <!-- lot 7: space s9, occupied -->
        <space x="36.9" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 8: space s6, free -->
        <space x="26.5" y="-8.55" angle="0" width="2.6" length="5.3"/> <!-- lot 9: space s2, free -->
    </parkingArea>

    <!-- Kerbs behind both rows (unfilled poly = a wall of lineWidth). -->
    <poly id="kerb_north" type="kerb" color="gray" fill="0" lineWidth="0.2" shape="18.5,8.9 47.5,8.9"/>
    <poly id="kerb_south" type="kerb" color="gray" fill="0" lineWidth="0.2" shape="18.5,-8.9 47.5,-8.9"/>

    <!-- Painted lines between the spaces: not obstacles (hypark ignores type parking_marking). -->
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
</additional>
