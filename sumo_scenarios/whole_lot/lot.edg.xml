<?xml version="1.0" encoding="UTF-8"?>
<!-- The entrance road, then the aisle: one-way eastbound, a single 6 m lane centred on y = 0 (spreadType center); the exit road goes on east. -->
<edges>
    <edge id="entry" from="entry_w" to="aisle_w" numLanes="1" width="6" speed="5.56" spreadType="center"/>
    <edge id="aisle" from="aisle_w" to="aisle_e" numLanes="1" width="6" speed="5.56" spreadType="center"/>
    <edge id="exit" from="aisle_e" to="exit_e" numLanes="1" width="3.5" speed="5.56" spreadType="center"/>
</edges>
