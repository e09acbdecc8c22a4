<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T21:06:22.114866+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.x-number value="5"/>
        <grid.y-number value="8"/>
        <grid.x-length value="270"/>
        <grid.y-length value="80"/>
    </grid_network>

    <output>
        <output-file value="grid-two-way.net.xml"/>
        <plain-output-prefix value="grid-plain"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.speed value="13.89"/>
        <default.junctions.type value="traffic_light"/>
    </building_defaults>

</netgenerateConfiguration>
-->

<nodes version="1.20" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1080.00,560.00" origBoundary="0.00,0.00,1080.00,560.00" projParameter="!"/>

    <node id="A0" x="0.00" y="0.00" type="traffic_light" tl="A0"/>
    <node id="A1" x="0.00" y="80.00" type="traffic_light" tl="A1"/>
    <node id="A2" x="0.00" y="160.00" type="traffic_light" tl="A2"/>
    <node id="A3" x="0.00" y="240.00" type="traffic_light" tl="A3"/>
    <node id="A4" x="0.00" y="320.00" type="traffic_light" tl="A4"/>
    <node id="A5" x="0.00" y="400.00" type="traffic_light" tl="A5"/>
    <node id="A6" x="0.00" y="480.00" type="traffic_light" tl="A6"/>
    <node id="A7" x="0.00" y="560.00" type="traffic_light" tl="A7"/>
    <node id="B0" x="270.00" y="0.00" type="traffic_light" tl="B0"/>
    <node id="B1" x="270.00" y="80.00" type="traffic_light" tl="B1"/>
    <node id="B2" x="270.00" y="160.00" type="traffic_light" tl="B2"/>
    <node id="B3" x="270.00" y="240.00" type="traffic_light" tl="B3"/>
    <node id="B4" x="270.00" y="320.00" type="traffic_light" tl="B4"/>
    <node id="B5" x="270.00" y="400.00" type="traffic_light" tl="B5"/>
    <node id="B6" x="270.00" y="480.00" type="traffic_light" tl="B6"/>
    <node id="B7" x="270.00" y="560.00" type="traffic_light" tl="B7"/>
    <node id="C0" x="540.00" y="0.00" type="traffic_light" tl="C0"/>
    <node id="C1" x="540.00" y="80.00" type="traffic_light" tl="C1"/>
    <node id="C2" x="540.00" y="160.00" type="traffic_light" tl="C2"/>
    <node id="C3" x="540.00" y="240.00" type="traffic_light" tl="C3"/>
    <node id="C4" x="540.00" y="320.00" type="traffic_light" tl="C4"/>
    <node id="C5" x="540.00" y="400.00" type="traffic_light" tl="C5"/>
    <node id="C6" x="540.00" y="480.00" type="traffic_light" tl="C6"/>
    <node id="C7" x="540.00" y="560.00" type="traffic_light" tl="C7"/>
    <node id="D0" x="810.00" y="0.00" type="traffic_light" tl="D0"/>
    <node id="D1" x="810.00" y="80.00" type="traffic_light" tl="D1"/>
    <node id="D2" x="810.00" y="160.00" type="traffic_light" tl="D2"/>
    <node id="D3" x="810.00" y="240.00" type="traffic_light" tl="D3"/>
    <node id="D4" x="810.00" y="320.00" type="traffic_light" tl="D4"/>
    <node id="D5" x="810.00" y="400.00" type="traffic_light" tl="D5"/>
    <node id="D6" x="810.00" y="480.00" type="traffic_light" tl="D6"/>
    <node id="D7" x="810.00" y="560.00" type="traffic_light" tl="D7"/>
    <node id="E0" x="1080.00" y="0.00" type="traffic_light" tl="E0"/>
    <node id="E1" x="1080.00" y="80.00" type="traffic_light" tl="E1"/>
    <node id="E2" x="1080.00" y="160.00" type="traffic_light" tl="E2"/>
    <node id="E3" x="1080.00" y="240.00" type="traffic_light" tl="E3"/>
    <node id="E4" x="1080.00" y="320.00" type="traffic_light" tl="E4"/>
    <node id="E5" x="1080.00" y="400.00" type="traffic_light" tl="E5"/>
    <node id="E6" x="1080.00" y="480.00" type="traffic_light" tl="E6"/>
    <node id="E7" x="1080.00" y="560.00" type="traffic_light" tl="E7"/>
</nodes>
