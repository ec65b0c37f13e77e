<?xml version="1.0" encoding="UTF-8"?>
<!-- A parking lot: one straight east-west aisle. -->
<nodes>
    <node id="aisle_w" x="0" y="0"/>
    <node id="aisle_e" x="70" y="0"/>
</nodes>
