<?xml version="1.0" encoding="UTF-8"?>
<!-- A parking lot with one straight aisle from west to east. -->
<nodes>
    <node id="aisle_w" x="0" y="0"/>
    <node id="aisle_e" x="60" y="0"/>
</nodes>
