<?xml version="1.0" encoding="UTF-8"?>
<!-- Twelve perpendicular spaces (2.6 m x 5.3 m) along the north wall, in four groups
     of three with a 0.6 m x 0.6 m pillar between groups. The spaces run from
     y = 7.7 (aisle side) to 13 (0.35 m off the wall face); between them and
     the south wall 7.55 m stay free.
     A <space> puts a parked car's front bumper at (x, y) with navigation
     heading 180 - angle: angle 180 = nose north (to the wall), 0 = nose south.
     SUMO fills the lots in the order listed, first free lot first: the ego's
     space is lot 0 (the ego departs first), then the occupied spaces, then the
     free ones. Comments give the lot index and the space (k-th from the west). -->
<additional>
    <parkingArea id="garage_row" lane="garage_aisle_0" startPos="0" endPos="34" roadsideCapacity="0">
        <space x="14.5" y="13" angle="180" width="2.6" length="5.3"/> <!-- lot 0: space 4, the ego -->
        <space x="11.9" y="13" angle="180" width="2.6" length="5.3"/> <!-- lot 1: space 3, occupied -->
        <space x="17.1" y="7.7" angle="0" width="2.6" length="5.3"/> <!-- lot 2: space 5, occupied -->
        <space x="3.3" y="13" angle="180" width="2.6" length="5.3"/> <!-- lot 3: space 0, occupied -->
        <space x="5.9" y="13" angle="180" width="2.6" length="5.3"/> <!-- lot 4: space 1, occupied -->
        <space x="23.1" y="13" angle="180" width="2.6" length="5.3"/> <!-- lot 5: space 7, occupied -->
        <space x="29.1" y="7.7" angle="0" width="2.6" length="5.3"/> <!-- lot 6: space 9, occupied -->
        <space x="31.7" y="13" angle="180" width="2.6" length="5.3"/> <!-- lot 7: space 10, occupied -->
        <space x="8.5" y="13" angle="180" width="2.6" length="5.3"/> <!-- lot 8: space 2, free -->
        <space x="20.5" y="13" angle="180" width="2.6" length="5.3"/> <!-- lot 9: space 6, free -->
        <space x="25.7" y="13" angle="180" width="2.6" length="5.3"/> <!-- lot 10: space 8, free -->
        <space x="34.3" y="13" angle="180" width="2.6" length="5.3"/> <!-- lot 11: space 11, free -->
    </parkingArea>

    <!-- The garage walls (0.3 m, unfilled poly = a wall of lineWidth), open in the
         east wall for y = 1..7 where the aisle leaves. -->
    <poly id="garage_walls" type="wall" color="90,90,90" fill="0" lineWidth="0.3" shape="40,7 40,13.5 0,13.5 0,0 40,0 40,1"/>

    <!-- Pillars between the groups of spaces. -->
    <poly id="pillar_0" type="pillar" color="90,90,90" fill="1" shape="9.9,8.4 10.5,8.4 10.5,9 9.9,9"/>
    <poly id="pillar_1" type="pillar" color="90,90,90" fill="1" shape="18.5,8.4 19.1,8.4 19.1,9 18.5,9"/>
    <poly id="pillar_2" type="pillar" color="90,90,90" fill="1" shape="27.1,8.4 27.7,8.4 27.7,9 27.1,9"/>
</additional>
