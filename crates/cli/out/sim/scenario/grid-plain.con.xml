<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T21:06:22.115496+00:00 by Eclipse SUMO netgenerate 1.28.0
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

<connections version="1.20" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1"/>
    <connection from="A0A1" to="A1A0" fromLane="1" toLane="1"/>

    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1"/>
    <connection from="A0B0" to="B0A0" fromLane="1" toLane="1"/>

    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1"/>

    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1"/>
    <connection from="A1A2" to="A2A1" fromLane="1" toLane="1"/>

    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1"/>
    <connection from="A1B1" to="B1A1" fromLane="1" toLane="1"/>

    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1"/>
    <connection from="A2A1" to="A1A2" fromLane="1" toLane="1"/>

    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1"/>
    <connection from="A2A3" to="A3A2" fromLane="1" toLane="1"/>

    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1"/>
    <connection from="A2B2" to="B2A2" fromLane="1" toLane="1"/>

    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1"/>
    <connection from="A3A2" to="A2A3" fromLane="1" toLane="1"/>

    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0"/>
    <connection from="A3A4" to="A4A5" fromLane="0" toLane="0"/>
    <connection from="A3A4" to="A4A5" fromLane="1" toLane="1"/>
    <connection from="A3A4" to="A4A3" fromLane="1" toLane="1"/>

    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1"/>
    <connection from="A3B3" to="B3B4" fromLane="1" toLane="1"/>
    <connection from="A3B3" to="B3A3" fromLane="1" toLane="1"/>

    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1"/>
    <connection from="A4A3" to="A3B3" fromLane="1" toLane="1"/>
    <connection from="A4A3" to="A3A4" fromLane="1" toLane="1"/>

    <connection from="A4A5" to="A5B5" fromLane="0" toLane="0"/>
    <connection from="A4A5" to="A5A6" fromLane="0" toLane="0"/>
    <connection from="A4A5" to="A5A6" fromLane="1" toLane="1"/>
    <connection from="A4A5" to="A5A4" fromLane="1" toLane="1"/>

    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1"/>
    <connection from="A4B4" to="B4B5" fromLane="1" toLane="1"/>
    <connection from="A4B4" to="B4A4" fromLane="1" toLane="1"/>

    <connection from="A5A4" to="A4A3" fromLane="0" toLane="0"/>
    <connection from="A5A4" to="A4A3" fromLane="1" toLane="1"/>
    <connection from="A5A4" to="A4B4" fromLane="1" toLane="1"/>
    <connection from="A5A4" to="A4A5" fromLane="1" toLane="1"/>

    <connection from="A5A6" to="A6B6" fromLane="0" toLane="0"/>
    <connection from="A5A6" to="A6A7" fromLane="0" toLane="0"/>
    <connection from="A5A6" to="A6A7" fromLane="1" toLane="1"/>
    <connection from="A5A6" to="A6A5" fromLane="1" toLane="1"/>

    <connection from="A5B5" to="B5B4" fromLane="0" toLane="0"/>
    <connection from="A5B5" to="B5C5" fromLane="0" toLane="0"/>
    <connection from="A5B5" to="B5C5" fromLane="1" toLane="1"/>
    <connection from="A5B5" to="B5B6" fromLane="1" toLane="1"/>
    <connection from="A5B5" to="B5A5" fromLane="1" toLane="1"/>

    <connection from="A6A5" to="A5A4" fromLane="0" toLane="0"/>
    <connection from="A6A5" to="A5A4" fromLane="1" toLane="1"/>
    <connection from="A6A5" to="A5B5" fromLane="1" toLane="1"/>
    <connection from="A6A5" to="A5A6" fromLane="1" toLane="1"/>

    <connection from="A6A7" to="A7B7" fromLane="0" toLane="0"/>
    <connection from="A6A7" to="A7B7" fromLane="1" toLane="1"/>

    <connection from="A6B6" to="B6B5" fromLane="0" toLane="0"/>
    <connection from="A6B6" to="B6C6" fromLane="0" toLane="0"/>
    <connection from="A6B6" to="B6C6" fromLane="1" toLane="1"/>
    <connection from="A6B6" to="B6B7" fromLane="1" toLane="1"/>
    <connection from="A6B6" to="B6A6" fromLane="1" toLane="1"/>

    <connection from="A7A6" to="A6A5" fromLane="0" toLane="0"/>
    <connection from="A7A6" to="A6A5" fromLane="1" toLane="1"/>
    <connection from="A7A6" to="A6B6" fromLane="1" toLane="1"/>
    <connection from="A7A6" to="A6A7" fromLane="1" toLane="1"/>

    <connection from="A7B7" to="B7B6" fromLane="0" toLane="0"/>
    <connection from="A7B7" to="B7C7" fromLane="0" toLane="0"/>
    <connection from="A7B7" to="B7C7" fromLane="1" toLane="1"/>
    <connection from="A7B7" to="B7A7" fromLane="1" toLane="1"/>

    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1"/>

    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1"/>
    <connection from="B0B1" to="B1B0" fromLane="1" toLane="1"/>

    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1"/>
    <connection from="B0C0" to="C0B0" fromLane="1" toLane="1"/>

    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1"/>
    <connection from="B1A1" to="A1B1" fromLane="1" toLane="1"/>

    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1"/>
    <connection from="B1B0" to="B0B1" fromLane="1" toLane="1"/>

    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1"/>
    <connection from="B1B2" to="B2B1" fromLane="1" toLane="1"/>

    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1"/>
    <connection from="B1C1" to="C1B1" fromLane="1" toLane="1"/>

    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1"/>
    <connection from="B2A2" to="A2B2" fromLane="1" toLane="1"/>

    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1"/>
    <connection from="B2B1" to="B1B2" fromLane="1" toLane="1"/>

    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1"/>
    <connection from="B2B3" to="B3B2" fromLane="1" toLane="1"/>

    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1"/>
    <connection from="B2C2" to="C2B2" fromLane="1" toLane="1"/>

    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0"/>
    <connection from="B3A3" to="A3A4" fromLane="1" toLane="1"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1"/>
    <connection from="B3A3" to="A3B3" fromLane="1" toLane="1"/>

    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1"/>
    <connection from="B3B2" to="B2B3" fromLane="1" toLane="1"/>

    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1"/>
    <connection from="B3B4" to="B4A4" fromLane="1" toLane="1"/>
    <connection from="B3B4" to="B4B3" fromLane="1" toLane="1"/>

    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1"/>
    <connection from="B3C3" to="C3B3" fromLane="1" toLane="1"/>

    <connection from="B4A4" to="A4A5" fromLane="0" toLane="0"/>
    <connection from="B4A4" to="A4A5" fromLane="1" toLane="1"/>
    <connection from="B4A4" to="A4A3" fromLane="1" toLane="1"/>
    <connection from="B4A4" to="A4B4" fromLane="1" toLane="1"/>

    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1"/>
    <connection from="B4B3" to="B3B4" fromLane="1" toLane="1"/>

    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1"/>
    <connection from="B4B5" to="B5A5" fromLane="1" toLane="1"/>
    <connection from="B4B5" to="B5B4" fromLane="1" toLane="1"/>

    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1"/>
    <connection from="B4C4" to="C4B4" fromLane="1" toLane="1"/>

    <connection from="B5A5" to="A5A6" fromLane="0" toLane="0"/>
    <connection from="B5A5" to="A5A6" fromLane="1" toLane="1"/>
    <connection from="B5A5" to="A5A4" fromLane="1" toLane="1"/>
    <connection from="B5A5" to="A5B5" fromLane="1" toLane="1"/>

    <connection from="B5B4" to="B4A4" fromLane="0" toLane="0"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1"/>
    <connection from="B5B4" to="B4C4" fromLane="1" toLane="1"/>
    <connection from="B5B4" to="B4B5" fromLane="1" toLane="1"/>

    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0"/>
    <connection from="B5B6" to="B6B7" fromLane="0" toLane="0"/>
    <connection from="B5B6" to="B6B7" fromLane="1" toLane="1"/>
    <connection from="B5B6" to="B6A6" fromLane="1" toLane="1"/>
    <connection from="B5B6" to="B6B5" fromLane="1" toLane="1"/>

    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1"/>
    <connection from="B5C5" to="C5C6" fromLane="1" toLane="1"/>
    <connection from="B5C5" to="C5B5" fromLane="1" toLane="1"/>

    <connection from="B6A6" to="A6A7" fromLane="0" toLane="0"/>
    <connection from="B6A6" to="A6A7" fromLane="1" toLane="1"/>
    <connection from="B6A6" to="A6A5" fromLane="1" toLane="1"/>
    <connection from="B6A6" to="A6B6" fromLane="1" toLane="1"/>

    <connection from="B6B5" to="B5A5" fromLane="0" toLane="0"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0"/>
    <connection from="B6B5" to="B5B4" fromLane="1" toLane="1"/>
    <connection from="B6B5" to="B5C5" fromLane="1" toLane="1"/>
    <connection from="B6B5" to="B5B6" fromLane="1" toLane="1"/>

    <connection from="B6B7" to="B7C7" fromLane="0" toLane="0"/>
    <connection from="B6B7" to="B7C7" fromLane="1" toLane="1"/>
    <connection from="B6B7" to="B7A7" fromLane="1" toLane="1"/>
    <connection from="B6B7" to="B7B6" fromLane="1" toLane="1"/>

    <connection from="B6C6" to="C6C5" fromLane="0" toLane="0"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0"/>
    <connection from="B6C6" to="C6D6" fromLane="1" toLane="1"/>
    <connection from="B6C6" to="C6C7" fromLane="1" toLane="1"/>
    <connection from="B6C6" to="C6B6" fromLane="1" toLane="1"/>

    <connection from="B7A7" to="A7A6" fromLane="0" toLane="0"/>
    <connection from="B7A7" to="A7A6" fromLane="1" toLane="1"/>

    <connection from="B7B6" to="B6A6" fromLane="0" toLane="0"/>
    <connection from="B7B6" to="B6B5" fromLane="0" toLane="0"/>
    <connection from="B7B6" to="B6B5" fromLane="1" toLane="1"/>
    <connection from="B7B6" to="B6C6" fromLane="1" toLane="1"/>
    <connection from="B7B6" to="B6B7" fromLane="1" toLane="1"/>

    <connection from="B7C7" to="C7C6" fromLane="0" toLane="0"/>
    <connection from="B7C7" to="C7D7" fromLane="0" toLane="0"/>
    <connection from="B7C7" to="C7D7" fromLane="1" toLane="1"/>
    <connection from="B7C7" to="C7B7" fromLane="1" toLane="1"/>

    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1"/>
    <connection from="C0B0" to="B0C0" fromLane="1" toLane="1"/>

    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1"/>
    <connection from="C0C1" to="C1C0" fromLane="1" toLane="1"/>

    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1"/>
    <connection from="C0D0" to="D0C0" fromLane="1" toLane="1"/>

    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1"/>
    <connection from="C1B1" to="B1C1" fromLane="1" toLane="1"/>

    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1"/>
    <connection from="C1C0" to="C0C1" fromLane="1" toLane="1"/>

    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1"/>
    <connection from="C1C2" to="C2C1" fromLane="1" toLane="1"/>

    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1"/>
    <connection from="C1D1" to="D1C1" fromLane="1" toLane="1"/>

    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1"/>
    <connection from="C2B2" to="B2C2" fromLane="1" toLane="1"/>

    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1"/>
    <connection from="C2C1" to="C1C2" fromLane="1" toLane="1"/>

    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1"/>
    <connection from="C2C3" to="C3C2" fromLane="1" toLane="1"/>

    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1"/>
    <connection from="C2D2" to="D2C2" fromLane="1" toLane="1"/>

    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1"/>
    <connection from="C3B3" to="B3C3" fromLane="1" toLane="1"/>

    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1"/>
    <connection from="C3C2" to="C2C3" fromLane="1" toLane="1"/>

    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1"/>
    <connection from="C3C4" to="C4C3" fromLane="1" toLane="1"/>

    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1"/>
    <connection from="C3D3" to="D3C3" fromLane="1" toLane="1"/>

    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1"/>
    <connection from="C4B4" to="B4C4" fromLane="1" toLane="1"/>

    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1"/>
    <connection from="C4C3" to="C3C4" fromLane="1" toLane="1"/>

    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0"/>
    <connection from="C4C5" to="C5C6" fromLane="0" toLane="0"/>
    <connection from="C4C5" to="C5C6" fromLane="1" toLane="1"/>
    <connection from="C4C5" to="C5B5" fromLane="1" toLane="1"/>
    <connection from="C4C5" to="C5C4" fromLane="1" toLane="1"/>

    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1"/>
    <connection from="C4D4" to="D4C4" fromLane="1" toLane="1"/>

    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0"/>
    <connection from="C5B5" to="B5A5" fromLane="0" toLane="0"/>
    <connection from="C5B5" to="B5A5" fromLane="1" toLane="1"/>
    <connection from="C5B5" to="B5B4" fromLane="1" toLane="1"/>
    <connection from="C5B5" to="B5C5" fromLane="1" toLane="1"/>

    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1"/>
    <connection from="C5C4" to="C4C5" fromLane="1" toLane="1"/>

    <connection from="C5C6" to="C6D6" fromLane="0" toLane="0"/>
    <connection from="C5C6" to="C6C7" fromLane="0" toLane="0"/>
    <connection from="C5C6" to="C6C7" fromLane="1" toLane="1"/>
    <connection from="C5C6" to="C6B6" fromLane="1" toLane="1"/>
    <connection from="C5C6" to="C6C5" fromLane="1" toLane="1"/>

    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0"/>
    <connection from="C5D5" to="D5E5" fromLane="0" toLane="0"/>
    <connection from="C5D5" to="D5E5" fromLane="1" toLane="1"/>
    <connection from="C5D5" to="D5D6" fromLane="1" toLane="1"/>
    <connection from="C5D5" to="D5C5" fromLane="1" toLane="1"/>

    <connection from="C6B6" to="B6B7" fromLane="0" toLane="0"/>
    <connection from="C6B6" to="B6A6" fromLane="0" toLane="0"/>
    <connection from="C6B6" to="B6A6" fromLane="1" toLane="1"/>
    <connection from="C6B6" to="B6B5" fromLane="1" toLane="1"/>
    <connection from="C6B6" to="B6C6" fromLane="1" toLane="1"/>

    <connection from="C6C5" to="C5B5" fromLane="0" toLane="0"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0"/>
    <connection from="C6C5" to="C5C4" fromLane="1" toLane="1"/>
    <connection from="C6C5" to="C5D5" fromLane="1" toLane="1"/>
    <connection from="C6C5" to="C5C6" fromLane="1" toLane="1"/>

    <connection from="C6C7" to="C7D7" fromLane="0" toLane="0"/>
    <connection from="C6C7" to="C7D7" fromLane="1" toLane="1"/>
    <connection from="C6C7" to="C7B7" fromLane="1" toLane="1"/>
    <connection from="C6C7" to="C7C6" fromLane="1" toLane="1"/>

    <connection from="C6D6" to="D6D5" fromLane="0" toLane="0"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="0"/>
    <connection from="C6D6" to="D6E6" fromLane="1" toLane="1"/>
    <connection from="C6D6" to="D6D7" fromLane="1" toLane="1"/>
    <connection from="C6D6" to="D6C6" fromLane="1" toLane="1"/>

    <connection from="C7B7" to="B7A7" fromLane="0" toLane="0"/>
    <connection from="C7B7" to="B7A7" fromLane="1" toLane="1"/>
    <connection from="C7B7" to="B7B6" fromLane="1" toLane="1"/>
    <connection from="C7B7" to="B7C7" fromLane="1" toLane="1"/>

    <connection from="C7C6" to="C6B6" fromLane="0" toLane="0"/>
    <connection from="C7C6" to="C6C5" fromLane="0" toLane="0"/>
    <connection from="C7C6" to="C6C5" fromLane="1" toLane="1"/>
    <connection from="C7C6" to="C6D6" fromLane="1" toLane="1"/>
    <connection from="C7C6" to="C6C7" fromLane="1" toLane="1"/>

    <connection from="C7D7" to="D7D6" fromLane="0" toLane="0"/>
    <connection from="C7D7" to="D7E7" fromLane="0" toLane="0"/>
    <connection from="C7D7" to="D7E7" fromLane="1" toLane="1"/>
    <connection from="C7D7" to="D7C7" fromLane="1" toLane="1"/>

    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1"/>
    <connection from="D0C0" to="C0D0" fromLane="1" toLane="1"/>

    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1"/>
    <connection from="D0D1" to="D1D0" fromLane="1" toLane="1"/>

    <connection from="D0E0" to="E0E1" fromLane="0" toLane="0"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1"/>

    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1"/>
    <connection from="D1C1" to="C1D1" fromLane="1" toLane="1"/>

    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1"/>
    <connection from="D1D0" to="D0D1" fromLane="1" toLane="1"/>

    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1"/>
    <connection from="D1D2" to="D2D1" fromLane="1" toLane="1"/>

    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0"/>
    <connection from="D1E1" to="E1E0" fromLane="1" toLane="1"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1"/>
    <connection from="D1E1" to="E1D1" fromLane="1" toLane="1"/>

    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1"/>
    <connection from="D2C2" to="C2D2" fromLane="1" toLane="1"/>

    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1"/>
    <connection from="D2D1" to="D1D2" fromLane="1" toLane="1"/>

    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1"/>
    <connection from="D2D3" to="D3D2" fromLane="1" toLane="1"/>

    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0"/>
    <connection from="D2E2" to="E2E1" fromLane="1" toLane="1"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1"/>
    <connection from="D2E2" to="E2D2" fromLane="1" toLane="1"/>

    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1"/>
    <connection from="D3C3" to="C3D3" fromLane="1" toLane="1"/>

    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="1"/>
    <connection from="D3D2" to="D2D3" fromLane="1" toLane="1"/>

    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1"/>
    <connection from="D3D4" to="D4D3" fromLane="1" toLane="1"/>

    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0"/>
    <connection from="D3E3" to="E3E2" fromLane="1" toLane="1"/>
    <connection from="D3E3" to="E3E4" fromLane="1" toLane="1"/>
    <connection from="D3E3" to="E3D3" fromLane="1" toLane="1"/>

    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1"/>
    <connection from="D4C4" to="C4D4" fromLane="1" toLane="1"/>

    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="1"/>
    <connection from="D4D3" to="D3D4" fromLane="1" toLane="1"/>

    <connection from="D4D5" to="D5E5" fromLane="0" toLane="0"/>
    <connection from="D4D5" to="D5D6" fromLane="0" toLane="0"/>
    <connection from="D4D5" to="D5D6" fromLane="1" toLane="1"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1"/>
    <connection from="D4D5" to="D5D4" fromLane="1" toLane="1"/>

    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0"/>
    <connection from="D4E4" to="E4E3" fromLane="1" toLane="1"/>
    <connection from="D4E4" to="E4E5" fromLane="1" toLane="1"/>
    <connection from="D4E4" to="E4D4" fromLane="1" toLane="1"/>

    <connection from="D5C5" to="C5C6" fromLane="0" toLane="0"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1"/>
    <connection from="D5C5" to="C5D5" fromLane="1" toLane="1"/>

    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1"/>
    <connection from="D5D4" to="D4E4" fromLane="1" toLane="1"/>
    <connection from="D5D4" to="D4D5" fromLane="1" toLane="1"/>

    <connection from="D5D6" to="D6E6" fromLane="0" toLane="0"/>
    <connection from="D5D6" to="D6D7" fromLane="0" toLane="0"/>
    <connection from="D5D6" to="D6D7" fromLane="1" toLane="1"/>
    <connection from="D5D6" to="D6C6" fromLane="1" toLane="1"/>
    <connection from="D5D6" to="D6D5" fromLane="1" toLane="1"/>

    <connection from="D5E5" to="E5E4" fromLane="0" toLane="0"/>
    <connection from="D5E5" to="E5E4" fromLane="1" toLane="1"/>
    <connection from="D5E5" to="E5E6" fromLane="1" toLane="1"/>
    <connection from="D5E5" to="E5D5" fromLane="1" toLane="1"/>

    <connection from="D6C6" to="C6C7" fromLane="0" toLane="0"/>
    <connection from="D6C6" to="C6B6" fromLane="0" toLane="0"/>
    <connection from="D6C6" to="C6B6" fromLane="1" toLane="1"/>
    <connection from="D6C6" to="C6C5" fromLane="1" toLane="1"/>
    <connection from="D6C6" to="C6D6" fromLane="1" toLane="1"/>

    <connection from="D6D5" to="D5C5" fromLane="0" toLane="0"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0"/>
    <connection from="D6D5" to="D5D4" fromLane="1" toLane="1"/>
    <connection from="D6D5" to="D5E5" fromLane="1" toLane="1"/>
    <connection from="D6D5" to="D5D6" fromLane="1" toLane="1"/>

    <connection from="D6D7" to="D7E7" fromLane="0" toLane="0"/>
    <connection from="D6D7" to="D7E7" fromLane="1" toLane="1"/>
    <connection from="D6D7" to="D7C7" fromLane="1" toLane="1"/>
    <connection from="D6D7" to="D7D6" fromLane="1" toLane="1"/>

    <connection from="D6E6" to="E6E5" fromLane="0" toLane="0"/>
    <connection from="D6E6" to="E6E5" fromLane="1" toLane="1"/>
    <connection from="D6E6" to="E6E7" fromLane="1" toLane="1"/>
    <connection from="D6E6" to="E6D6" fromLane="1" toLane="1"/>

    <connection from="D7C7" to="C7B7" fromLane="0" toLane="0"/>
    <connection from="D7C7" to="C7B7" fromLane="1" toLane="1"/>
    <connection from="D7C7" to="C7C6" fromLane="1" toLane="1"/>
    <connection from="D7C7" to="C7D7" fromLane="1" toLane="1"/>

    <connection from="D7D6" to="D6C6" fromLane="0" toLane="0"/>
    <connection from="D7D6" to="D6D5" fromLane="0" toLane="0"/>
    <connection from="D7D6" to="D6D5" fromLane="1" toLane="1"/>
    <connection from="D7D6" to="D6E6" fromLane="1" toLane="1"/>
    <connection from="D7D6" to="D6D7" fromLane="1" toLane="1"/>

    <connection from="D7E7" to="E7E6" fromLane="0" toLane="0"/>
    <connection from="D7E7" to="E7E6" fromLane="1" toLane="1"/>

    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1"/>
    <connection from="E0D0" to="D0E0" fromLane="1" toLane="1"/>

    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="1"/>
    <connection from="E0E1" to="E1E0" fromLane="1" toLane="1"/>

    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1"/>
    <connection from="E1D1" to="D1D0" fromLane="1" toLane="1"/>
    <connection from="E1D1" to="D1E1" fromLane="1" toLane="1"/>

    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0"/>
    <connection from="E1E0" to="E0D0" fromLane="1" toLane="1"/>

    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1"/>
    <connection from="E1E2" to="E2E1" fromLane="1" toLane="1"/>

    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1"/>
    <connection from="E2D2" to="D2E2" fromLane="1" toLane="1"/>

    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1"/>
    <connection from="E2E1" to="E1E2" fromLane="1" toLane="1"/>

    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1"/>
    <connection from="E2E3" to="E3E2" fromLane="1" toLane="1"/>

    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1"/>
    <connection from="E3D3" to="D3D2" fromLane="1" toLane="1"/>
    <connection from="E3D3" to="D3E3" fromLane="1" toLane="1"/>

    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1"/>
    <connection from="E3E2" to="E2E3" fromLane="1" toLane="1"/>

    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0"/>
    <connection from="E3E4" to="E4E5" fromLane="1" toLane="1"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1"/>
    <connection from="E3E4" to="E4E3" fromLane="1" toLane="1"/>

    <connection from="E4D4" to="D4D5" fromLane="0" toLane="0"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1"/>
    <connection from="E4D4" to="D4E4" fromLane="1" toLane="1"/>

    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1"/>
    <connection from="E4E3" to="E3E4" fromLane="1" toLane="1"/>

    <connection from="E4E5" to="E5E6" fromLane="0" toLane="0"/>
    <connection from="E4E5" to="E5E6" fromLane="1" toLane="1"/>
    <connection from="E4E5" to="E5D5" fromLane="1" toLane="1"/>
    <connection from="E4E5" to="E5E4" fromLane="1" toLane="1"/>

    <connection from="E5D5" to="D5D6" fromLane="0" toLane="0"/>
    <connection from="E5D5" to="D5C5" fromLane="0" toLane="0"/>
    <connection from="E5D5" to="D5C5" fromLane="1" toLane="1"/>
    <connection from="E5D5" to="D5D4" fromLane="1" toLane="1"/>
    <connection from="E5D5" to="D5E5" fromLane="1" toLane="1"/>

    <connection from="E5E4" to="E4D4" fromLane="0" toLane="0"/>
    <connection from="E5E4" to="E4E3" fromLane="0" toLane="0"/>
    <connection from="E5E4" to="E4E3" fromLane="1" toLane="1"/>
    <connection from="E5E4" to="E4E5" fromLane="1" toLane="1"/>

    <connection from="E5E6" to="E6E7" fromLane="0" toLane="0"/>
    <connection from="E5E6" to="E6E7" fromLane="1" toLane="1"/>
    <connection from="E5E6" to="E6D6" fromLane="1" toLane="1"/>
    <connection from="E5E6" to="E6E5" fromLane="1" toLane="1"/>

    <connection from="E6D6" to="D6D7" fromLane="0" toLane="0"/>
    <connection from="E6D6" to="D6C6" fromLane="0" toLane="0"/>
    <connection from="E6D6" to="D6C6" fromLane="1" toLane="1"/>
    <connection from="E6D6" to="D6D5" fromLane="1" toLane="1"/>
    <connection from="E6D6" to="D6E6" fromLane="1" toLane="1"/>

    <connection from="E6E5" to="E5D5" fromLane="0" toLane="0"/>
    <connection from="E6E5" to="E5E4" fromLane="0" toLane="0"/>
    <connection from="E6E5" to="E5E4" fromLane="1" toLane="1"/>
    <connection from="E6E5" to="E5E6" fromLane="1" toLane="1"/>

    <connection from="E6E7" to="E7D7" fromLane="0" toLane="0"/>
    <connection from="E6E7" to="E7D7" fromLane="1" toLane="1"/>

    <connection from="E7D7" to="D7C7" fromLane="0" toLane="0"/>
    <connection from="E7D7" to="D7C7" fromLane="1" toLane="1"/>
    <connection from="E7D7" to="D7D6" fromLane="1" toLane="1"/>
    <connection from="E7D7" to="D7E7" fromLane="1" toLane="1"/>

    <connection from="E7E6" to="E6D6" fromLane="0" toLane="0"/>
    <connection from="E7E6" to="E6E5" fromLane="0" toLane="0"/>
    <connection from="E7E6" to="E6E5" fromLane="1" toLane="1"/>
    <connection from="E7E6" to="E6E7" fromLane="1" toLane="1"/>

</connections>
