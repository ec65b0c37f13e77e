<?xml version="1.0" encoding="UTF-8"?>
<!-- The aisle: one-way eastbound, one 5.5 m lane centred on y = 0 (spreadType center). -->
<edges>
    <edge id="aisle" from="aisle_w" to="aisle_e" numLanes="1" width="5.5" speed="4.17" spreadType="center"/>
</edges>
