<?xml version="1.0" encoding="UTF-8"?>
<!-- One-way: the garage aisle (one 5 m lane centred on y = 4), the exit
     road from the door to the street, and the street to the network's end.
     netconvert ends the aisle lane at x = 38.5, where the door junction starts. -->
<edges>
    <edge id="garage_aisle" from="aisle_start" to="garage_door" numLanes="1" width="5" speed="2.78" spreadType="center"/>
    <edge id="garage_exit" from="garage_door" to="street_join" numLanes="1" width="3.5" speed="5.56" spreadType="center"/>
    <edge id="street" from="street_join" to="street_end" numLanes="1" width="3.5" speed="13.89" spreadType="center"/>
</edges>
