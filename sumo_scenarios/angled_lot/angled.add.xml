<?xml version="1.0" encoding="UTF-8"?>
<!-- Nine 45 degree spaces (2.6 m x 5.3 m) south of the one-way aisle, 3.68 m of
     aisle each: a car coming east turns right by 45 degrees to go in forwards.
     angle="45" gives the parked car navigation heading 180 - 45 = 135 (nose
     south-east, away from the aisle); (x, y) is its front bumper at the far
     end of the space. The spaces' aisle-side corners stay 0.25 m off the lane.
     SUMO fills the lots in the order listed, first free lot first: the
     occupied spaces come first, the free ones last. Comments give the lot
     index (hypark's space_index) and the space (k-th from the west). -->
<additional>
    <parkingArea id="angled_row" lane="aisle_0" startPos="14" endPos="51.16" roadsideCapacity="0">
        <space x="19.75" y="-7.67" angle="45" width="2.6" length="5.3"/> <!-- lot 0: space 0, occupied -->
        <space x="23.42" y="-7.67" angle="45" width="2.6" length="5.3"/> <!-- lot 1: space 1, occupied -->
        <space x="27.1" y="-7.67" angle="45" width="2.6" length="5.3"/> <!-- lot 2: space 2, occupied -->
        <space x="30.78" y="-7.67" angle="45" width="2.6" length="5.3"/> <!-- lot 3: space 3, occupied -->
        <space x="38.13" y="-7.67" angle="45" width="2.6" length="5.3"/> <!-- lot 4: space 5, occupied -->
        <space x="41.81" y="-7.67" angle="45" width="2.6" length="5.3"/> <!-- lot 5: space 6, occupied -->
        <space x="49.16" y="-7.67" angle="45" width="2.6" length="5.3"/> <!-- lot 6: space 8, occupied -->
        <space x="34.46" y="-7.67" angle="45" width="2.6" length="5.3"/> <!-- lot 7: space 4, free -->
        <space x="45.49" y="-7.67" angle="45" width="2.6" length="5.3"/> <!-- lot 8: space 7, free -->
    </parkingArea>

    <!-- Kerbs: behind the spaces and along the north side of the aisle. -->
    <poly id="kerb_south" type="kerb" color="gray" fill="0" lineWidth="0.2" shape="13,-8.89 52.16,-8.89"/>
    <poly id="kerb_north" type="kerb" color="gray" fill="0" lineWidth="0.2" shape="13,3.5 52.16,3.5"/>

    <!-- Painted lines between the spaces: not obstacles (hypark ignores type parking_marking). -->
    <poly id="mark_0" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="15.08,-4.84 18.83,-8.59"/>
    <poly id="mark_1" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="16.92,-3 22.51,-8.59"/>
    <poly id="mark_2" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="20.6,-3 26.18,-8.59"/>
    <poly id="mark_3" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="24.27,-3 29.86,-8.59"/>
    <poly id="mark_4" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="27.95,-3 33.54,-8.59"/>
    <poly id="mark_5" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="31.63,-3 37.21,-8.59"/>
    <poly id="mark_6" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="35.3,-3 40.89,-8.59"/>
    <poly id="mark_7" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="38.98,-3 44.57,-8.59"/>
    <poly id="mark_8" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="42.66,-3 48.24,-8.59"/>
    <poly id="mark_9" type="parking_marking" color="white" fill="0" lineWidth="0.1" layer="-1" shape="46.33,-3 50.08,-6.75"/>
</additional>
