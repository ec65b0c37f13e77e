<?xml version="1.0" encoding="UTF-8"?>
<!-- A straight 100 m street from west to east. -->
<nodes>
    <node id="street_w" x="0" y="0"/>
    <node id="street_e" x="100" y="0"/>
</nodes>
