<?xml version="1.0" encoding="UTF-8"?>
<!-- A two-way street, one 3.2 m lane per direction. With an opposite edge
     netconvert puts each lane right of the centre line: the eastbound lane is
     centred on y = -1.6, the westbound one on y = 1.6. -->
<edges>
    <edge id="eastbound" from="street_w" to="street_e" numLanes="1" width="3.2" speed="13.89"/>
    <edge id="westbound" from="street_e" to="street_w" numLanes="1" width="3.2" speed="13.89"/>
</edges>
