<?xml version="1.0" encoding="UTF-8"?>
<!-- The aisle: one-way eastbound, a single 6 m lane centred on y = 0
     (spreadType center), so the lane covers -3 <= y <= 3. -->
<edges>
    <edge id="aisle" from="aisle_w" to="aisle_e" numLanes="1" width="6" speed="5.56" spreadType="center"/>
</edges>
