<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T21:06:22.115311+00:00 by Eclipse SUMO netgenerate 1.28.0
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

<edges version="1.20" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="A0A1" from="A0" to="A1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A0B0" from="A0" to="B0" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A1A0" from="A1" to="A0" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A1A2" from="A1" to="A2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A1B1" from="A1" to="B1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A2A1" from="A2" to="A1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A2A3" from="A2" to="A3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A2B2" from="A2" to="B2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A3A2" from="A3" to="A2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A3A4" from="A3" to="A4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A3B3" from="A3" to="B3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A4A3" from="A4" to="A3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A4A5" from="A4" to="A5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A4B4" from="A4" to="B4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A5A4" from="A5" to="A4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A5A6" from="A5" to="A6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A5B5" from="A5" to="B5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A6A5" from="A6" to="A5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A6A7" from="A6" to="A7" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A6B6" from="A6" to="B6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A7A6" from="A7" to="A6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="A7B7" from="A7" to="B7" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B0A0" from="B0" to="A0" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B0B1" from="B0" to="B1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B0C0" from="B0" to="C0" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B1A1" from="B1" to="A1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B1B0" from="B1" to="B0" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B1B2" from="B1" to="B2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B1C1" from="B1" to="C1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B2A2" from="B2" to="A2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B2B1" from="B2" to="B1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B2B3" from="B2" to="B3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B2C2" from="B2" to="C2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B3A3" from="B3" to="A3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B3B2" from="B3" to="B2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B3B4" from="B3" to="B4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B3C3" from="B3" to="C3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B4A4" from="B4" to="A4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B4B3" from="B4" to="B3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B4B5" from="B4" to="B5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B4C4" from="B4" to="C4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B5A5" from="B5" to="A5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B5B4" from="B5" to="B4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B5B6" from="B5" to="B6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B5C5" from="B5" to="C5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B6A6" from="B6" to="A6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B6B5" from="B6" to="B5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B6B7" from="B6" to="B7" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B6C6" from="B6" to="C6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B7A7" from="B7" to="A7" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B7B6" from="B7" to="B6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="B7C7" from="B7" to="C7" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C0B0" from="C0" to="B0" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C0C1" from="C0" to="C1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C0D0" from="C0" to="D0" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C1B1" from="C1" to="B1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C1C0" from="C1" to="C0" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C1C2" from="C1" to="C2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C1D1" from="C1" to="D1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C2B2" from="C2" to="B2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C2C1" from="C2" to="C1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C2C3" from="C2" to="C3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C2D2" from="C2" to="D2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C3B3" from="C3" to="B3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C3C2" from="C3" to="C2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C3C4" from="C3" to="C4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C3D3" from="C3" to="D3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C4B4" from="C4" to="B4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C4C3" from="C4" to="C3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C4C5" from="C4" to="C5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C4D4" from="C4" to="D4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C5B5" from="C5" to="B5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C5C4" from="C5" to="C4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C5C6" from="C5" to="C6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C5D5" from="C5" to="D5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C6B6" from="C6" to="B6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C6C5" from="C6" to="C5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C6C7" from="C6" to="C7" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C6D6" from="C6" to="D6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C7B7" from="C7" to="B7" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C7C6" from="C7" to="C6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="C7D7" from="C7" to="D7" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D0C0" from="D0" to="C0" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D0D1" from="D0" to="D1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D0E0" from="D0" to="E0" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D1C1" from="D1" to="C1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D1D0" from="D1" to="D0" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D1D2" from="D1" to="D2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D1E1" from="D1" to="E1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D2C2" from="D2" to="C2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D2D1" from="D2" to="D1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D2D3" from="D2" to="D3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D2E2" from="D2" to="E2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D3C3" from="D3" to="C3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D3D2" from="D3" to="D2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D3D4" from="D3" to="D4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D3E3" from="D3" to="E3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D4C4" from="D4" to="C4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D4D3" from="D4" to="D3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D4D5" from="D4" to="D5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D4E4" from="D4" to="E4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D5C5" from="D5" to="C5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D5D4" from="D5" to="D4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D5D6" from="D5" to="D6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D5E5" from="D5" to="E5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D6C6" from="D6" to="C6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D6D5" from="D6" to="D5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D6D7" from="D6" to="D7" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D6E6" from="D6" to="E6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D7C7" from="D7" to="C7" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D7D6" from="D7" to="D6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="D7E7" from="D7" to="E7" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E0D0" from="E0" to="D0" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E0E1" from="E0" to="E1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E1D1" from="E1" to="D1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E1E0" from="E1" to="E0" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E1E2" from="E1" to="E2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E2D2" from="E2" to="D2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E2E1" from="E2" to="E1" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E2E3" from="E2" to="E3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E3D3" from="E3" to="D3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E3E2" from="E3" to="E2" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E3E4" from="E3" to="E4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E4D4" from="E4" to="D4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E4E3" from="E4" to="E3" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E4E5" from="E4" to="E5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E5D5" from="E5" to="D5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E5E4" from="E5" to="E4" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E5E6" from="E5" to="E6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E6D6" from="E6" to="D6" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E6E5" from="E6" to="E5" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E6E7" from="E6" to="E7" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E7D7" from="E7" to="D7" priority="-1" numLanes="2" speed="13.89"/>
    <edge id="E7E6" from="E7" to="E6" priority="-1" numLanes="2" speed="13.89"/>
</edges>
