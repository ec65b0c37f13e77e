<?xml version="1.0" encoding="UTF-8"?>
<!-- A garage (walls x = 0..40, y = 0..13.5) whose aisle leaves through the
     east wall onto a street that runs south. -->
<nodes>
    <node id="aisle_start" x="3" y="4"/>
    <node id="garage_door" x="40" y="4"/>
    <node id="street_join" x="52" y="4"/>
    <node id="street_end" x="52" y="-60"/>
</nodes>
