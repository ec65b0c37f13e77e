<?xml version="1.0" encoding="UTF-8"?>
<!-- A parallel parking strip (2.4 m wide) right of the eastbound lane:
     three roadside lots of 7 m from lane position 40 to 61. Lot i holds a
     car with its front bumper at lane position 40 + 7*(i+1), i.e. x = 47, 54, 61,
     at y = -4.4 (half the lane plus half the strip right of the lane centre),
     heading east. Lots 0 and 2 are taken, lot 1 is the ego's goal. -->
<additional>
    <parkingArea id="kerb_lots" lane="eastbound_0" startPos="40" endPos="61" roadsideCapacity="3" width="2.4"/>

    <!-- The kerb along the outer edge of the strip (unfilled poly = a wall of lineWidth). -->
    <poly id="kerb_south" type="kerb" color="gray" fill="0" lineWidth="0.15" shape="20,-5.67 80,-5.67"/>
</additional>
