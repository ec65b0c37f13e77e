<?xml version="1.0" encoding="UTF-8"?>
<!-- A parking lot: an entrance road, a straight one-way aisle from west to east, then an exit road. -->
<nodes>
    <node id="entry_w" x="-60" y="0"/>
    <node id="aisle_w" x="0" y="0"/>
    <node id="aisle_e" x="97" y="0"/>
    <node id="exit_e" x="127" y="0"/>
</nodes>
