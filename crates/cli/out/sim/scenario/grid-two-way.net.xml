<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T21:06:22.103539+00:00 by Eclipse SUMO netgenerate 1.28.0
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

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1080.00,560.00" origBoundary="0.00,0.00,1080.00,560.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="8.96" length="18.06" shape="-4.80,6.40 -4.10,1.50 -2.00,-2.00 1.50,-4.10 6.40,-4.80"/>
        <lane id=":A0_0_1" index="1" speed="7.66" length="12.90" shape="-1.60,6.40 -1.10,2.90 0.40,0.40 2.90,-1.10 6.40,-1.60"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="3.90" length="2.58" shape="6.40,4.80 5.70,4.90 5.20,5.20 4.90,5.70 4.80,6.40"/>
        <lane id=":A0_2_1" index="1" speed="6.08" length="7.74" shape="6.40,1.60 4.30,1.90 2.80,2.80 1.90,4.30 1.60,6.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,90.40 -4.80,69.60"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,90.40 -1.60,69.60"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,90.40 -0.89,85.44"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="3.65" length="1.44" shape="-1.60,90.40 -0.80,89.20"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="9.26" length="14.34" shape="-0.89,85.44 -0.85,85.15 1.40,81.40 5.15,79.15 10.40,78.40"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="3.65" length="3.23" shape="-0.80,89.20 0.00,88.80 0.80,89.20 1.60,90.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" shape="10.40,84.80 7.95,85.15 6.20,86.20 5.15,87.95 4.80,90.40"/>
        <lane id=":A1_4_1" index="1" speed="8.00" length="14.19" shape="10.40,81.60 6.55,82.15 3.80,83.80 2.15,86.55 1.60,90.40"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="9.26" length="19.35" shape="10.40,81.60 5.15,80.85 1.40,78.60 -0.85,74.85 -1.60,69.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="3.65" length="2.34" shape="10.40,81.60 9.20,80.80 8.80,80.00"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="3.65" length="2.34" shape="8.80,80.00 9.20,79.20 10.40,78.40"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" shape="4.80,69.60 5.15,72.05 6.20,73.80 7.95,74.85 10.40,75.20"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="20.80" shape="4.80,69.60 4.80,90.40"/>
        <lane id=":A1_9_1" index="1" speed="13.89" length="20.80" shape="1.60,69.60 1.60,90.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="3.65" length="1.44" shape="1.60,69.60 0.80,70.80"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="3.65" length="3.23" shape="0.80,70.80 0.00,71.20 -0.80,70.80 -1.60,69.60"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,170.40 -4.80,149.60"/>
        <lane id=":A2_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,170.40 -1.60,149.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,170.40 -0.89,165.44"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="3.65" length="1.44" shape="-1.60,170.40 -0.80,169.20"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="9.26" length="14.34" shape="-0.89,165.44 -0.85,165.15 1.40,161.40 5.15,159.15 10.40,158.40"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="3.65" length="3.23" shape="-0.80,169.20 0.00,168.80 0.80,169.20 1.60,170.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="6.51" length="9.03" shape="10.40,164.80 7.95,165.15 6.20,166.20 5.15,167.95 4.80,170.40"/>
        <lane id=":A2_4_1" index="1" speed="8.00" length="14.19" shape="10.40,161.60 6.55,162.15 3.80,163.80 2.15,166.55 1.60,170.40"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="9.26" length="19.35" shape="10.40,161.60 5.15,160.85 1.40,158.60 -0.85,154.85 -1.60,149.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="3.65" length="2.34" shape="10.40,161.60 9.20,160.80 8.80,160.00"/>
    </edge>
    <edge id=":A2_14" function="internal">
        <lane id=":A2_14_0" index="0" speed="3.65" length="2.34" shape="8.80,160.00 9.20,159.20 10.40,158.40"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="6.51" length="9.03" shape="4.80,149.60 5.15,152.05 6.20,153.80 7.95,154.85 10.40,155.20"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="13.89" length="20.80" shape="4.80,149.60 4.80,170.40"/>
        <lane id=":A2_9_1" index="1" speed="13.89" length="20.80" shape="1.60,149.60 1.60,170.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="3.65" length="1.44" shape="1.60,149.60 0.80,150.80"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="3.65" length="3.23" shape="0.80,150.80 0.00,151.20 -0.80,150.80 -1.60,149.60"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,250.40 -4.80,229.60"/>
        <lane id=":A3_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,250.40 -1.60,229.60"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,250.40 -0.89,245.44"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="3.65" length="1.44" shape="-1.60,250.40 -0.80,249.20"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" speed="9.26" length="14.34" shape="-0.89,245.44 -0.85,245.15 1.40,241.40 5.15,239.15 10.40,238.40"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" speed="3.65" length="3.23" shape="-0.80,249.20 0.00,248.80 0.80,249.20 1.60,250.40"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="6.51" length="9.03" shape="10.40,244.80 7.95,245.15 6.20,246.20 5.15,247.95 4.80,250.40"/>
        <lane id=":A3_4_1" index="1" speed="8.00" length="14.19" shape="10.40,241.60 6.55,242.15 3.80,243.80 2.15,246.55 1.60,250.40"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="9.26" length="19.35" shape="10.40,241.60 5.15,240.85 1.40,238.60 -0.85,234.85 -1.60,229.60"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" speed="3.65" length="2.34" shape="10.40,241.60 9.20,240.80 8.80,240.00"/>
    </edge>
    <edge id=":A3_14" function="internal">
        <lane id=":A3_14_0" index="0" speed="3.65" length="2.34" shape="8.80,240.00 9.20,239.20 10.40,238.40"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="6.51" length="9.03" shape="4.80,229.60 5.15,232.05 6.20,233.80 7.95,234.85 10.40,235.20"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="13.89" length="20.80" shape="4.80,229.60 4.80,250.40"/>
        <lane id=":A3_9_1" index="1" speed="13.89" length="20.80" shape="1.60,229.60 1.60,250.40"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" speed="3.65" length="1.44" shape="1.60,229.60 0.80,230.80"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" speed="3.65" length="3.23" shape="0.80,230.80 0.00,231.20 -0.80,230.80 -1.60,229.60"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,330.40 -4.80,309.60"/>
        <lane id=":A4_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,330.40 -1.60,309.60"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,330.40 -0.89,325.44"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="3.65" length="1.44" shape="-1.60,330.40 -0.80,329.20"/>
    </edge>
    <edge id=":A4_12" function="internal">
        <lane id=":A4_12_0" index="0" speed="9.26" length="14.34" shape="-0.89,325.44 -0.85,325.15 1.40,321.40 5.15,319.15 10.40,318.40"/>
    </edge>
    <edge id=":A4_13" function="internal">
        <lane id=":A4_13_0" index="0" speed="3.65" length="3.23" shape="-0.80,329.20 0.00,328.80 0.80,329.20 1.60,330.40"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" speed="6.51" length="9.03" shape="10.40,324.80 7.95,325.15 6.20,326.20 5.15,327.95 4.80,330.40"/>
        <lane id=":A4_4_1" index="1" speed="8.00" length="14.19" shape="10.40,321.60 6.55,322.15 3.80,323.80 2.15,326.55 1.60,330.40"/>
    </edge>
    <edge id=":A4_6" function="internal">
        <lane id=":A4_6_0" index="0" speed="9.26" length="19.35" shape="10.40,321.60 5.15,320.85 1.40,318.60 -0.85,314.85 -1.60,309.60"/>
    </edge>
    <edge id=":A4_7" function="internal">
        <lane id=":A4_7_0" index="0" speed="3.65" length="2.34" shape="10.40,321.60 9.20,320.80 8.80,320.00"/>
    </edge>
    <edge id=":A4_14" function="internal">
        <lane id=":A4_14_0" index="0" speed="3.65" length="2.34" shape="8.80,320.00 9.20,319.20 10.40,318.40"/>
    </edge>
    <edge id=":A4_8" function="internal">
        <lane id=":A4_8_0" index="0" speed="6.51" length="9.03" shape="4.80,309.60 5.15,312.05 6.20,313.80 7.95,314.85 10.40,315.20"/>
    </edge>
    <edge id=":A4_9" function="internal">
        <lane id=":A4_9_0" index="0" speed="13.89" length="20.80" shape="4.80,309.60 4.80,330.40"/>
        <lane id=":A4_9_1" index="1" speed="13.89" length="20.80" shape="1.60,309.60 1.60,330.40"/>
    </edge>
    <edge id=":A4_11" function="internal">
        <lane id=":A4_11_0" index="0" speed="3.65" length="1.44" shape="1.60,309.60 0.80,310.80"/>
    </edge>
    <edge id=":A4_15" function="internal">
        <lane id=":A4_15_0" index="0" speed="3.65" length="3.23" shape="0.80,310.80 0.00,311.20 -0.80,310.80 -1.60,309.60"/>
    </edge>
    <edge id=":A5_0" function="internal">
        <lane id=":A5_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,410.40 -4.80,389.60"/>
        <lane id=":A5_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,410.40 -1.60,389.60"/>
    </edge>
    <edge id=":A5_2" function="internal">
        <lane id=":A5_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,410.40 -0.89,405.44"/>
    </edge>
    <edge id=":A5_3" function="internal">
        <lane id=":A5_3_0" index="0" speed="3.65" length="1.44" shape="-1.60,410.40 -0.80,409.20"/>
    </edge>
    <edge id=":A5_12" function="internal">
        <lane id=":A5_12_0" index="0" speed="9.26" length="14.34" shape="-0.89,405.44 -0.85,405.15 1.40,401.40 5.15,399.15 10.40,398.40"/>
    </edge>
    <edge id=":A5_13" function="internal">
        <lane id=":A5_13_0" index="0" speed="3.65" length="3.23" shape="-0.80,409.20 0.00,408.80 0.80,409.20 1.60,410.40"/>
    </edge>
    <edge id=":A5_4" function="internal">
        <lane id=":A5_4_0" index="0" speed="6.51" length="9.03" shape="10.40,404.80 7.95,405.15 6.20,406.20 5.15,407.95 4.80,410.40"/>
        <lane id=":A5_4_1" index="1" speed="8.00" length="14.19" shape="10.40,401.60 6.55,402.15 3.80,403.80 2.15,406.55 1.60,410.40"/>
    </edge>
    <edge id=":A5_6" function="internal">
        <lane id=":A5_6_0" index="0" speed="9.26" length="19.35" shape="10.40,401.60 5.15,400.85 1.40,398.60 -0.85,394.85 -1.60,389.60"/>
    </edge>
    <edge id=":A5_7" function="internal">
        <lane id=":A5_7_0" index="0" speed="3.65" length="2.34" shape="10.40,401.60 9.20,400.80 8.80,400.00"/>
    </edge>
    <edge id=":A5_14" function="internal">
        <lane id=":A5_14_0" index="0" speed="3.65" length="2.34" shape="8.80,400.00 9.20,399.20 10.40,398.40"/>
    </edge>
    <edge id=":A5_8" function="internal">
        <lane id=":A5_8_0" index="0" speed="6.51" length="9.03" shape="4.80,389.60 5.15,392.05 6.20,393.80 7.95,394.85 10.40,395.20"/>
    </edge>
    <edge id=":A5_9" function="internal">
        <lane id=":A5_9_0" index="0" speed="13.89" length="20.80" shape="4.80,389.60 4.80,410.40"/>
        <lane id=":A5_9_1" index="1" speed="13.89" length="20.80" shape="1.60,389.60 1.60,410.40"/>
    </edge>
    <edge id=":A5_11" function="internal">
        <lane id=":A5_11_0" index="0" speed="3.65" length="1.44" shape="1.60,389.60 0.80,390.80"/>
    </edge>
    <edge id=":A5_15" function="internal">
        <lane id=":A5_15_0" index="0" speed="3.65" length="3.23" shape="0.80,390.80 0.00,391.20 -0.80,390.80 -1.60,389.60"/>
    </edge>
    <edge id=":A6_0" function="internal">
        <lane id=":A6_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,490.40 -4.80,469.60"/>
        <lane id=":A6_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,490.40 -1.60,469.60"/>
    </edge>
    <edge id=":A6_2" function="internal">
        <lane id=":A6_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,490.40 -0.89,485.44"/>
    </edge>
    <edge id=":A6_3" function="internal">
        <lane id=":A6_3_0" index="0" speed="3.65" length="1.44" shape="-1.60,490.40 -0.80,489.20"/>
    </edge>
    <edge id=":A6_12" function="internal">
        <lane id=":A6_12_0" index="0" speed="9.26" length="14.34" shape="-0.89,485.44 -0.85,485.15 1.40,481.40 5.15,479.15 10.40,478.40"/>
    </edge>
    <edge id=":A6_13" function="internal">
        <lane id=":A6_13_0" index="0" speed="3.65" length="3.23" shape="-0.80,489.20 0.00,488.80 0.80,489.20 1.60,490.40"/>
    </edge>
    <edge id=":A6_4" function="internal">
        <lane id=":A6_4_0" index="0" speed="6.51" length="9.03" shape="10.40,484.80 7.95,485.15 6.20,486.20 5.15,487.95 4.80,490.40"/>
        <lane id=":A6_4_1" index="1" speed="8.00" length="14.19" shape="10.40,481.60 6.55,482.15 3.80,483.80 2.15,486.55 1.60,490.40"/>
    </edge>
    <edge id=":A6_6" function="internal">
        <lane id=":A6_6_0" index="0" speed="9.26" length="19.35" shape="10.40,481.60 5.15,480.85 1.40,478.60 -0.85,474.85 -1.60,469.60"/>
    </edge>
    <edge id=":A6_7" function="internal">
        <lane id=":A6_7_0" index="0" speed="3.65" length="2.34" shape="10.40,481.60 9.20,480.80 8.80,480.00"/>
    </edge>
    <edge id=":A6_14" function="internal">
        <lane id=":A6_14_0" index="0" speed="3.65" length="2.34" shape="8.80,480.00 9.20,479.20 10.40,478.40"/>
    </edge>
    <edge id=":A6_8" function="internal">
        <lane id=":A6_8_0" index="0" speed="6.51" length="9.03" shape="4.80,469.60 5.15,472.05 6.20,473.80 7.95,474.85 10.40,475.20"/>
    </edge>
    <edge id=":A6_9" function="internal">
        <lane id=":A6_9_0" index="0" speed="13.89" length="20.80" shape="4.80,469.60 4.80,490.40"/>
        <lane id=":A6_9_1" index="1" speed="13.89" length="20.80" shape="1.60,469.60 1.60,490.40"/>
    </edge>
    <edge id=":A6_11" function="internal">
        <lane id=":A6_11_0" index="0" speed="3.65" length="1.44" shape="1.60,469.60 0.80,470.80"/>
    </edge>
    <edge id=":A6_15" function="internal">
        <lane id=":A6_15_0" index="0" speed="3.65" length="3.23" shape="0.80,470.80 0.00,471.20 -0.80,470.80 -1.60,469.60"/>
    </edge>
    <edge id=":A7_0" function="internal">
        <lane id=":A7_0_0" index="0" speed="8.96" length="18.06" shape="6.40,564.80 1.50,564.10 -2.00,562.00 -4.10,558.50 -4.80,553.60"/>
        <lane id=":A7_0_1" index="1" speed="7.66" length="12.90" shape="6.40,561.60 2.90,561.10 0.40,559.60 -1.10,557.10 -1.60,553.60"/>
    </edge>
    <edge id=":A7_2" function="internal">
        <lane id=":A7_2_0" index="0" speed="3.90" length="2.58" shape="4.80,553.60 4.90,554.30 5.20,554.80 5.70,555.10 6.40,555.20"/>
        <lane id=":A7_2_1" index="1" speed="6.08" length="7.74" shape="1.60,553.60 1.90,555.70 2.80,557.20 4.30,558.10 6.40,558.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="265.20,10.40 264.85,7.95 263.80,6.20 262.05,5.15 259.60,4.80"/>
        <lane id=":B0_0_1" index="1" speed="8.00" length="14.19" shape="268.40,10.40 267.85,6.55 266.20,3.80 263.45,2.15 259.60,1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="9.26" length="19.35" shape="268.40,10.40 269.15,5.15 271.40,1.40 275.15,-0.85 280.40,-1.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="3.65" length="2.34" shape="268.40,10.40 269.20,9.20 270.00,8.80"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="3.65" length="2.34" shape="270.00,8.80 270.80,9.20 271.60,10.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="6.51" length="9.03" shape="280.40,4.80 277.95,5.15 276.20,6.20 275.15,7.95 274.80,10.40"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="13.89" length="20.80" shape="280.40,4.80 259.60,4.80"/>
        <lane id=":B0_5_1" index="1" speed="13.89" length="20.80" shape="280.40,1.60 259.60,1.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="3.65" length="1.44" shape="280.40,1.60 279.20,0.80"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="3.65" length="3.23" shape="279.20,0.80 278.80,0.00 279.20,-0.80 280.40,-1.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="13.89" length="20.80" shape="259.60,-4.80 280.40,-4.80"/>
        <lane id=":B0_8_1" index="1" speed="13.89" length="20.80" shape="259.60,-1.60 280.40,-1.60"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="9.26" length="5.01" shape="259.60,-1.60 264.56,-0.89"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="3.65" length="1.44" shape="259.60,-1.60 260.80,-0.80"/>
    </edge>
    <edge id=":B0_14" function="internal">
        <lane id=":B0_14_0" index="0" speed="9.26" length="14.34" shape="264.56,-0.89 264.85,-0.85 268.60,1.40 270.85,5.15 271.60,10.40"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="3.65" length="3.23" shape="260.80,-0.80 261.20,0.00 260.80,0.80 259.60,1.60"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="265.20,90.40 264.85,87.95 263.80,86.20 262.05,85.15 259.60,84.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" shape="265.20,90.40 265.20,69.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" shape="268.40,90.40 268.40,69.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" shape="268.40,90.40 269.11,85.44"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="3.65" length="1.44" shape="268.40,90.40 269.20,89.20"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" speed="9.26" length="14.34" shape="269.11,85.44 269.15,85.15 271.40,81.40 275.15,79.15 280.40,78.40"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" speed="3.65" length="3.23" shape="269.20,89.20 270.00,88.80 270.80,89.20 271.60,90.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="6.51" length="9.03" shape="280.40,84.80 277.95,85.15 276.20,86.20 275.15,87.95 274.80,90.40"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="13.89" length="20.80" shape="280.40,84.80 259.60,84.80"/>
        <lane id=":B1_6_1" index="1" speed="13.89" length="20.80" shape="280.40,81.60 259.60,81.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="9.26" length="5.01" shape="280.40,81.60 275.44,80.89"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="3.65" length="1.44" shape="280.40,81.60 279.20,80.80"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" speed="9.26" length="14.34" shape="275.44,80.89 275.15,80.85 271.40,78.60 269.15,74.85 268.40,69.60"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" speed="3.65" length="3.23" shape="279.20,80.80 278.80,80.00 279.20,79.20 280.40,78.40"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="6.51" length="9.03" shape="274.80,69.60 275.15,72.05 276.20,73.80 277.95,74.85 280.40,75.20"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="13.89" length="20.80" shape="274.80,69.60 274.80,90.40"/>
        <lane id=":B1_11_1" index="1" speed="13.89" length="20.80" shape="271.60,69.60 271.60,90.40"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="9.26" length="5.01" shape="271.60,69.60 270.89,74.56"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="3.65" length="1.44" shape="271.60,69.60 270.80,70.80"/>
    </edge>
    <edge id=":B1_24" function="internal">
        <lane id=":B1_24_0" index="0" speed="9.26" length="14.34" shape="270.89,74.56 270.85,74.85 268.60,78.60 264.85,80.85 259.60,81.60"/>
    </edge>
    <edge id=":B1_25" function="internal">
        <lane id=":B1_25_0" index="0" speed="3.65" length="3.23" shape="270.80,70.80 270.00,71.20 269.20,70.80 268.40,69.60"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="6.51" length="9.03" shape="259.60,75.20 262.05,74.85 263.80,73.80 264.85,72.05 265.20,69.60"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="13.89" length="20.80" shape="259.60,75.20 280.40,75.20"/>
        <lane id=":B1_16_1" index="1" speed="13.89" length="20.80" shape="259.60,78.40 280.40,78.40"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="9.26" length="5.01" shape="259.60,78.40 264.56,79.11"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="3.65" length="1.44" shape="259.60,78.40 260.80,79.20"/>
    </edge>
    <edge id=":B1_26" function="internal">
        <lane id=":B1_26_0" index="0" speed="9.26" length="14.34" shape="264.56,79.11 264.85,79.15 268.60,81.40 270.85,85.15 271.60,90.40"/>
    </edge>
    <edge id=":B1_27" function="internal">
        <lane id=":B1_27_0" index="0" speed="3.65" length="3.23" shape="260.80,79.20 261.20,80.00 260.80,80.80 259.60,81.60"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="265.20,170.40 264.85,167.95 263.80,166.20 262.05,165.15 259.60,164.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" shape="265.20,170.40 265.20,149.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" shape="268.40,170.40 268.40,149.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" shape="268.40,170.40 269.11,165.44"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="3.65" length="1.44" shape="268.40,170.40 269.20,169.20"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" speed="9.26" length="14.34" shape="269.11,165.44 269.15,165.15 271.40,161.40 275.15,159.15 280.40,158.40"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" speed="3.65" length="3.23" shape="269.20,169.20 270.00,168.80 270.80,169.20 271.60,170.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="6.51" length="9.03" shape="280.40,164.80 277.95,165.15 276.20,166.20 275.15,167.95 274.80,170.40"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="13.89" length="20.80" shape="280.40,164.80 259.60,164.80"/>
        <lane id=":B2_6_1" index="1" speed="13.89" length="20.80" shape="280.40,161.60 259.60,161.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="9.26" length="5.01" shape="280.40,161.60 275.44,160.89"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="3.65" length="1.44" shape="280.40,161.60 279.20,160.80"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" speed="9.26" length="14.34" shape="275.44,160.89 275.15,160.85 271.40,158.60 269.15,154.85 268.40,149.60"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" speed="3.65" length="3.23" shape="279.20,160.80 278.80,160.00 279.20,159.20 280.40,158.40"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="6.51" length="9.03" shape="274.80,149.60 275.15,152.05 276.20,153.80 277.95,154.85 280.40,155.20"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="13.89" length="20.80" shape="274.80,149.60 274.80,170.40"/>
        <lane id=":B2_11_1" index="1" speed="13.89" length="20.80" shape="271.60,149.60 271.60,170.40"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="9.26" length="5.01" shape="271.60,149.60 270.89,154.56"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="3.65" length="1.44" shape="271.60,149.60 270.80,150.80"/>
    </edge>
    <edge id=":B2_24" function="internal">
        <lane id=":B2_24_0" index="0" speed="9.26" length="14.34" shape="270.89,154.56 270.85,154.85 268.60,158.60 264.85,160.85 259.60,161.60"/>
    </edge>
    <edge id=":B2_25" function="internal">
        <lane id=":B2_25_0" index="0" speed="3.65" length="3.23" shape="270.80,150.80 270.00,151.20 269.20,150.80 268.40,149.60"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="6.51" length="9.03" shape="259.60,155.20 262.05,154.85 263.80,153.80 264.85,152.05 265.20,149.60"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="13.89" length="20.80" shape="259.60,155.20 280.40,155.20"/>
        <lane id=":B2_16_1" index="1" speed="13.89" length="20.80" shape="259.60,158.40 280.40,158.40"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="9.26" length="5.01" shape="259.60,158.40 264.56,159.11"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="3.65" length="1.44" shape="259.60,158.40 260.80,159.20"/>
    </edge>
    <edge id=":B2_26" function="internal">
        <lane id=":B2_26_0" index="0" speed="9.26" length="14.34" shape="264.56,159.11 264.85,159.15 268.60,161.40 270.85,165.15 271.60,170.40"/>
    </edge>
    <edge id=":B2_27" function="internal">
        <lane id=":B2_27_0" index="0" speed="3.65" length="3.23" shape="260.80,159.20 261.20,160.00 260.80,160.80 259.60,161.60"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="265.20,250.40 264.85,247.95 263.80,246.20 262.05,245.15 259.60,244.80"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="20.80" shape="265.20,250.40 265.20,229.60"/>
        <lane id=":B3_1_1" index="1" speed="13.89" length="20.80" shape="268.40,250.40 268.40,229.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="9.26" length="5.01" shape="268.40,250.40 269.11,245.44"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="3.65" length="1.44" shape="268.40,250.40 269.20,249.20"/>
    </edge>
    <edge id=":B3_20" function="internal">
        <lane id=":B3_20_0" index="0" speed="9.26" length="14.34" shape="269.11,245.44 269.15,245.15 271.40,241.40 275.15,239.15 280.40,238.40"/>
    </edge>
    <edge id=":B3_21" function="internal">
        <lane id=":B3_21_0" index="0" speed="3.65" length="3.23" shape="269.20,249.20 270.00,248.80 270.80,249.20 271.60,250.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="6.51" length="9.03" shape="280.40,244.80 277.95,245.15 276.20,246.20 275.15,247.95 274.80,250.40"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="13.89" length="20.80" shape="280.40,244.80 259.60,244.80"/>
        <lane id=":B3_6_1" index="1" speed="13.89" length="20.80" shape="280.40,241.60 259.60,241.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="9.26" length="5.01" shape="280.40,241.60 275.44,240.89"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="3.65" length="1.44" shape="280.40,241.60 279.20,240.80"/>
    </edge>
    <edge id=":B3_22" function="internal">
        <lane id=":B3_22_0" index="0" speed="9.26" length="14.34" shape="275.44,240.89 275.15,240.85 271.40,238.60 269.15,234.85 268.40,229.60"/>
    </edge>
    <edge id=":B3_23" function="internal">
        <lane id=":B3_23_0" index="0" speed="3.65" length="3.23" shape="279.20,240.80 278.80,240.00 279.20,239.20 280.40,238.40"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="6.51" length="9.03" shape="274.80,229.60 275.15,232.05 276.20,233.80 277.95,234.85 280.40,235.20"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="13.89" length="20.80" shape="274.80,229.60 274.80,250.40"/>
        <lane id=":B3_11_1" index="1" speed="13.89" length="20.80" shape="271.60,229.60 271.60,250.40"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="9.26" length="5.01" shape="271.60,229.60 270.89,234.56"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="3.65" length="1.44" shape="271.60,229.60 270.80,230.80"/>
    </edge>
    <edge id=":B3_24" function="internal">
        <lane id=":B3_24_0" index="0" speed="9.26" length="14.34" shape="270.89,234.56 270.85,234.85 268.60,238.60 264.85,240.85 259.60,241.60"/>
    </edge>
    <edge id=":B3_25" function="internal">
        <lane id=":B3_25_0" index="0" speed="3.65" length="3.23" shape="270.80,230.80 270.00,231.20 269.20,230.80 268.40,229.60"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="6.51" length="9.03" shape="259.60,235.20 262.05,234.85 263.80,233.80 264.85,232.05 265.20,229.60"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="13.89" length="20.80" shape="259.60,235.20 280.40,235.20"/>
        <lane id=":B3_16_1" index="1" speed="13.89" length="20.80" shape="259.60,238.40 280.40,238.40"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="9.26" length="5.01" shape="259.60,238.40 264.56,239.11"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="3.65" length="1.44" shape="259.60,238.40 260.80,239.20"/>
    </edge>
    <edge id=":B3_26" function="internal">
        <lane id=":B3_26_0" index="0" speed="9.26" length="14.34" shape="264.56,239.11 264.85,239.15 268.60,241.40 270.85,245.15 271.60,250.40"/>
    </edge>
    <edge id=":B3_27" function="internal">
        <lane id=":B3_27_0" index="0" speed="3.65" length="3.23" shape="260.80,239.20 261.20,240.00 260.80,240.80 259.60,241.60"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.51" length="9.03" shape="265.20,330.40 264.85,327.95 263.80,326.20 262.05,325.15 259.60,324.80"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="20.80" shape="265.20,330.40 265.20,309.60"/>
        <lane id=":B4_1_1" index="1" speed="13.89" length="20.80" shape="268.40,330.40 268.40,309.60"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="9.26" length="5.01" shape="268.40,330.40 269.11,325.44"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="3.65" length="1.44" shape="268.40,330.40 269.20,329.20"/>
    </edge>
    <edge id=":B4_20" function="internal">
        <lane id=":B4_20_0" index="0" speed="9.26" length="14.34" shape="269.11,325.44 269.15,325.15 271.40,321.40 275.15,319.15 280.40,318.40"/>
    </edge>
    <edge id=":B4_21" function="internal">
        <lane id=":B4_21_0" index="0" speed="3.65" length="3.23" shape="269.20,329.20 270.00,328.80 270.80,329.20 271.60,330.40"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="6.51" length="9.03" shape="280.40,324.80 277.95,325.15 276.20,326.20 275.15,327.95 274.80,330.40"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="13.89" length="20.80" shape="280.40,324.80 259.60,324.80"/>
        <lane id=":B4_6_1" index="1" speed="13.89" length="20.80" shape="280.40,321.60 259.60,321.60"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="9.26" length="5.01" shape="280.40,321.60 275.44,320.89"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="3.65" length="1.44" shape="280.40,321.60 279.20,320.80"/>
    </edge>
    <edge id=":B4_22" function="internal">
        <lane id=":B4_22_0" index="0" speed="9.26" length="14.34" shape="275.44,320.89 275.15,320.85 271.40,318.60 269.15,314.85 268.40,309.60"/>
    </edge>
    <edge id=":B4_23" function="internal">
        <lane id=":B4_23_0" index="0" speed="3.65" length="3.23" shape="279.20,320.80 278.80,320.00 279.20,319.20 280.40,318.40"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="6.51" length="9.03" shape="274.80,309.60 275.15,312.05 276.20,313.80 277.95,314.85 280.40,315.20"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="13.89" length="20.80" shape="274.80,309.60 274.80,330.40"/>
        <lane id=":B4_11_1" index="1" speed="13.89" length="20.80" shape="271.60,309.60 271.60,330.40"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="9.26" length="5.01" shape="271.60,309.60 270.89,314.56"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" speed="3.65" length="1.44" shape="271.60,309.60 270.80,310.80"/>
    </edge>
    <edge id=":B4_24" function="internal">
        <lane id=":B4_24_0" index="0" speed="9.26" length="14.34" shape="270.89,314.56 270.85,314.85 268.60,318.60 264.85,320.85 259.60,321.60"/>
    </edge>
    <edge id=":B4_25" function="internal">
        <lane id=":B4_25_0" index="0" speed="3.65" length="3.23" shape="270.80,310.80 270.00,311.20 269.20,310.80 268.40,309.60"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="6.51" length="9.03" shape="259.60,315.20 262.05,314.85 263.80,313.80 264.85,312.05 265.20,309.60"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="13.89" length="20.80" shape="259.60,315.20 280.40,315.20"/>
        <lane id=":B4_16_1" index="1" speed="13.89" length="20.80" shape="259.60,318.40 280.40,318.40"/>
    </edge>
    <edge id=":B4_18" function="internal">
        <lane id=":B4_18_0" index="0" speed="9.26" length="5.01" shape="259.60,318.40 264.56,319.11"/>
    </edge>
    <edge id=":B4_19" function="internal">
        <lane id=":B4_19_0" index="0" speed="3.65" length="1.44" shape="259.60,318.40 260.80,319.20"/>
    </edge>
    <edge id=":B4_26" function="internal">
        <lane id=":B4_26_0" index="0" speed="9.26" length="14.34" shape="264.56,319.11 264.85,319.15 268.60,321.40 270.85,325.15 271.60,330.40"/>
    </edge>
    <edge id=":B4_27" function="internal">
        <lane id=":B4_27_0" index="0" speed="3.65" length="3.23" shape="260.80,319.20 261.20,320.00 260.80,320.80 259.60,321.60"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="6.51" length="9.03" shape="265.20,410.40 264.85,407.95 263.80,406.20 262.05,405.15 259.60,404.80"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="13.89" length="20.80" shape="265.20,410.40 265.20,389.60"/>
        <lane id=":B5_1_1" index="1" speed="13.89" length="20.80" shape="268.40,410.40 268.40,389.60"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="9.26" length="5.01" shape="268.40,410.40 269.11,405.44"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="3.65" length="1.44" shape="268.40,410.40 269.20,409.20"/>
    </edge>
    <edge id=":B5_20" function="internal">
        <lane id=":B5_20_0" index="0" speed="9.26" length="14.34" shape="269.11,405.44 269.15,405.15 271.40,401.40 275.15,399.15 280.40,398.40"/>
    </edge>
    <edge id=":B5_21" function="internal">
        <lane id=":B5_21_0" index="0" speed="3.65" length="3.23" shape="269.20,409.20 270.00,408.80 270.80,409.20 271.60,410.40"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="6.51" length="9.03" shape="280.40,404.80 277.95,405.15 276.20,406.20 275.15,407.95 274.80,410.40"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="13.89" length="20.80" shape="280.40,404.80 259.60,404.80"/>
        <lane id=":B5_6_1" index="1" speed="13.89" length="20.80" shape="280.40,401.60 259.60,401.60"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="9.26" length="5.01" shape="280.40,401.60 275.44,400.89"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="3.65" length="1.44" shape="280.40,401.60 279.20,400.80"/>
    </edge>
    <edge id=":B5_22" function="internal">
        <lane id=":B5_22_0" index="0" speed="9.26" length="14.34" shape="275.44,400.89 275.15,400.85 271.40,398.60 269.15,394.85 268.40,389.60"/>
    </edge>
    <edge id=":B5_23" function="internal">
        <lane id=":B5_23_0" index="0" speed="3.65" length="3.23" shape="279.20,400.80 278.80,400.00 279.20,399.20 280.40,398.40"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" speed="6.51" length="9.03" shape="274.80,389.60 275.15,392.05 276.20,393.80 277.95,394.85 280.40,395.20"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="13.89" length="20.80" shape="274.80,389.60 274.80,410.40"/>
        <lane id=":B5_11_1" index="1" speed="13.89" length="20.80" shape="271.60,389.60 271.60,410.40"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" speed="9.26" length="5.01" shape="271.60,389.60 270.89,394.56"/>
    </edge>
    <edge id=":B5_14" function="internal">
        <lane id=":B5_14_0" index="0" speed="3.65" length="1.44" shape="271.60,389.60 270.80,390.80"/>
    </edge>
    <edge id=":B5_24" function="internal">
        <lane id=":B5_24_0" index="0" speed="9.26" length="14.34" shape="270.89,394.56 270.85,394.85 268.60,398.60 264.85,400.85 259.60,401.60"/>
    </edge>
    <edge id=":B5_25" function="internal">
        <lane id=":B5_25_0" index="0" speed="3.65" length="3.23" shape="270.80,390.80 270.00,391.20 269.20,390.80 268.40,389.60"/>
    </edge>
    <edge id=":B5_15" function="internal">
        <lane id=":B5_15_0" index="0" speed="6.51" length="9.03" shape="259.60,395.20 262.05,394.85 263.80,393.80 264.85,392.05 265.20,389.60"/>
    </edge>
    <edge id=":B5_16" function="internal">
        <lane id=":B5_16_0" index="0" speed="13.89" length="20.80" shape="259.60,395.20 280.40,395.20"/>
        <lane id=":B5_16_1" index="1" speed="13.89" length="20.80" shape="259.60,398.40 280.40,398.40"/>
    </edge>
    <edge id=":B5_18" function="internal">
        <lane id=":B5_18_0" index="0" speed="9.26" length="5.01" shape="259.60,398.40 264.56,399.11"/>
    </edge>
    <edge id=":B5_19" function="internal">
        <lane id=":B5_19_0" index="0" speed="3.65" length="1.44" shape="259.60,398.40 260.80,399.20"/>
    </edge>
    <edge id=":B5_26" function="internal">
        <lane id=":B5_26_0" index="0" speed="9.26" length="14.34" shape="264.56,399.11 264.85,399.15 268.60,401.40 270.85,405.15 271.60,410.40"/>
    </edge>
    <edge id=":B5_27" function="internal">
        <lane id=":B5_27_0" index="0" speed="3.65" length="3.23" shape="260.80,399.20 261.20,400.00 260.80,400.80 259.60,401.60"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="6.51" length="9.03" shape="265.20,490.40 264.85,487.95 263.80,486.20 262.05,485.15 259.60,484.80"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="13.89" length="20.80" shape="265.20,490.40 265.20,469.60"/>
        <lane id=":B6_1_1" index="1" speed="13.89" length="20.80" shape="268.40,490.40 268.40,469.60"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="9.26" length="5.01" shape="268.40,490.40 269.11,485.44"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="3.65" length="1.44" shape="268.40,490.40 269.20,489.20"/>
    </edge>
    <edge id=":B6_20" function="internal">
        <lane id=":B6_20_0" index="0" speed="9.26" length="14.34" shape="269.11,485.44 269.15,485.15 271.40,481.40 275.15,479.15 280.40,478.40"/>
    </edge>
    <edge id=":B6_21" function="internal">
        <lane id=":B6_21_0" index="0" speed="3.65" length="3.23" shape="269.20,489.20 270.00,488.80 270.80,489.20 271.60,490.40"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" speed="6.51" length="9.03" shape="280.40,484.80 277.95,485.15 276.20,486.20 275.15,487.95 274.80,490.40"/>
    </edge>
    <edge id=":B6_6" function="internal">
        <lane id=":B6_6_0" index="0" speed="13.89" length="20.80" shape="280.40,484.80 259.60,484.80"/>
        <lane id=":B6_6_1" index="1" speed="13.89" length="20.80" shape="280.40,481.60 259.60,481.60"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" speed="9.26" length="5.01" shape="280.40,481.60 275.44,480.89"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" speed="3.65" length="1.44" shape="280.40,481.60 279.20,480.80"/>
    </edge>
    <edge id=":B6_22" function="internal">
        <lane id=":B6_22_0" index="0" speed="9.26" length="14.34" shape="275.44,480.89 275.15,480.85 271.40,478.60 269.15,474.85 268.40,469.60"/>
    </edge>
    <edge id=":B6_23" function="internal">
        <lane id=":B6_23_0" index="0" speed="3.65" length="3.23" shape="279.20,480.80 278.80,480.00 279.20,479.20 280.40,478.40"/>
    </edge>
    <edge id=":B6_10" function="internal">
        <lane id=":B6_10_0" index="0" speed="6.51" length="9.03" shape="274.80,469.60 275.15,472.05 276.20,473.80 277.95,474.85 280.40,475.20"/>
    </edge>
    <edge id=":B6_11" function="internal">
        <lane id=":B6_11_0" index="0" speed="13.89" length="20.80" shape="274.80,469.60 274.80,490.40"/>
        <lane id=":B6_11_1" index="1" speed="13.89" length="20.80" shape="271.60,469.60 271.60,490.40"/>
    </edge>
    <edge id=":B6_13" function="internal">
        <lane id=":B6_13_0" index="0" speed="9.26" length="5.01" shape="271.60,469.60 270.89,474.56"/>
    </edge>
    <edge id=":B6_14" function="internal">
        <lane id=":B6_14_0" index="0" speed="3.65" length="1.44" shape="271.60,469.60 270.80,470.80"/>
    </edge>
    <edge id=":B6_24" function="internal">
        <lane id=":B6_24_0" index="0" speed="9.26" length="14.34" shape="270.89,474.56 270.85,474.85 268.60,478.60 264.85,480.85 259.60,481.60"/>
    </edge>
    <edge id=":B6_25" function="internal">
        <lane id=":B6_25_0" index="0" speed="3.65" length="3.23" shape="270.80,470.80 270.00,471.20 269.20,470.80 268.40,469.60"/>
    </edge>
    <edge id=":B6_15" function="internal">
        <lane id=":B6_15_0" index="0" speed="6.51" length="9.03" shape="259.60,475.20 262.05,474.85 263.80,473.80 264.85,472.05 265.20,469.60"/>
    </edge>
    <edge id=":B6_16" function="internal">
        <lane id=":B6_16_0" index="0" speed="13.89" length="20.80" shape="259.60,475.20 280.40,475.20"/>
        <lane id=":B6_16_1" index="1" speed="13.89" length="20.80" shape="259.60,478.40 280.40,478.40"/>
    </edge>
    <edge id=":B6_18" function="internal">
        <lane id=":B6_18_0" index="0" speed="9.26" length="5.01" shape="259.60,478.40 264.56,479.11"/>
    </edge>
    <edge id=":B6_19" function="internal">
        <lane id=":B6_19_0" index="0" speed="3.65" length="1.44" shape="259.60,478.40 260.80,479.20"/>
    </edge>
    <edge id=":B6_26" function="internal">
        <lane id=":B6_26_0" index="0" speed="9.26" length="14.34" shape="264.56,479.11 264.85,479.15 268.60,481.40 270.85,485.15 271.60,490.40"/>
    </edge>
    <edge id=":B6_27" function="internal">
        <lane id=":B6_27_0" index="0" speed="3.65" length="3.23" shape="260.80,479.20 261.20,480.00 260.80,480.80 259.60,481.60"/>
    </edge>
    <edge id=":B7_0" function="internal">
        <lane id=":B7_0_0" index="0" speed="13.89" length="20.80" shape="280.40,564.80 259.60,564.80"/>
        <lane id=":B7_0_1" index="1" speed="13.89" length="20.80" shape="280.40,561.60 259.60,561.60"/>
    </edge>
    <edge id=":B7_2" function="internal">
        <lane id=":B7_2_0" index="0" speed="9.26" length="5.01" shape="280.40,561.60 275.44,560.89"/>
    </edge>
    <edge id=":B7_3" function="internal">
        <lane id=":B7_3_0" index="0" speed="3.65" length="1.44" shape="280.40,561.60 279.20,560.80"/>
    </edge>
    <edge id=":B7_12" function="internal">
        <lane id=":B7_12_0" index="0" speed="9.26" length="14.34" shape="275.44,560.89 275.15,560.85 271.40,558.60 269.15,554.85 268.40,549.60"/>
    </edge>
    <edge id=":B7_13" function="internal">
        <lane id=":B7_13_0" index="0" speed="3.65" length="3.23" shape="279.20,560.80 278.80,560.00 279.20,559.20 280.40,558.40"/>
    </edge>
    <edge id=":B7_4" function="internal">
        <lane id=":B7_4_0" index="0" speed="6.51" length="9.03" shape="274.80,549.60 275.15,552.05 276.20,553.80 277.95,554.85 280.40,555.20"/>
        <lane id=":B7_4_1" index="1" speed="8.00" length="14.19" shape="271.60,549.60 272.15,553.45 273.80,556.20 276.55,557.85 280.40,558.40"/>
    </edge>
    <edge id=":B7_6" function="internal">
        <lane id=":B7_6_0" index="0" speed="9.26" length="19.35" shape="271.60,549.60 270.85,554.85 268.60,558.60 264.85,560.85 259.60,561.60"/>
    </edge>
    <edge id=":B7_7" function="internal">
        <lane id=":B7_7_0" index="0" speed="3.65" length="2.34" shape="271.60,549.60 270.80,550.80 270.00,551.20"/>
    </edge>
    <edge id=":B7_14" function="internal">
        <lane id=":B7_14_0" index="0" speed="3.65" length="2.34" shape="270.00,551.20 269.20,550.80 268.40,549.60"/>
    </edge>
    <edge id=":B7_8" function="internal">
        <lane id=":B7_8_0" index="0" speed="6.51" length="9.03" shape="259.60,555.20 262.05,554.85 263.80,553.80 264.85,552.05 265.20,549.60"/>
    </edge>
    <edge id=":B7_9" function="internal">
        <lane id=":B7_9_0" index="0" speed="13.89" length="20.80" shape="259.60,555.20 280.40,555.20"/>
        <lane id=":B7_9_1" index="1" speed="13.89" length="20.80" shape="259.60,558.40 280.40,558.40"/>
    </edge>
    <edge id=":B7_11" function="internal">
        <lane id=":B7_11_0" index="0" speed="3.65" length="1.44" shape="259.60,558.40 260.80,559.20"/>
    </edge>
    <edge id=":B7_15" function="internal">
        <lane id=":B7_15_0" index="0" speed="3.65" length="3.23" shape="260.80,559.20 261.20,560.00 260.80,560.80 259.60,561.60"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="535.20,10.40 534.85,7.95 533.80,6.20 532.05,5.15 529.60,4.80"/>
        <lane id=":C0_0_1" index="1" speed="8.00" length="14.19" shape="538.40,10.40 537.85,6.55 536.20,3.80 533.45,2.15 529.60,1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="9.26" length="19.35" shape="538.40,10.40 539.15,5.15 541.40,1.40 545.15,-0.85 550.40,-1.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="3.65" length="2.34" shape="538.40,10.40 539.20,9.20 540.00,8.80"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="3.65" length="2.34" shape="540.00,8.80 540.80,9.20 541.60,10.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="6.51" length="9.03" shape="550.40,4.80 547.95,5.15 546.20,6.20 545.15,7.95 544.80,10.40"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="13.89" length="20.80" shape="550.40,4.80 529.60,4.80"/>
        <lane id=":C0_5_1" index="1" speed="13.89" length="20.80" shape="550.40,1.60 529.60,1.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="3.65" length="1.44" shape="550.40,1.60 549.20,0.80"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="3.65" length="3.23" shape="549.20,0.80 548.80,0.00 549.20,-0.80 550.40,-1.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="13.89" length="20.80" shape="529.60,-4.80 550.40,-4.80"/>
        <lane id=":C0_8_1" index="1" speed="13.89" length="20.80" shape="529.60,-1.60 550.40,-1.60"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="9.26" length="5.01" shape="529.60,-1.60 534.56,-0.89"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="3.65" length="1.44" shape="529.60,-1.60 530.80,-0.80"/>
    </edge>
    <edge id=":C0_14" function="internal">
        <lane id=":C0_14_0" index="0" speed="9.26" length="14.34" shape="534.56,-0.89 534.85,-0.85 538.60,1.40 540.85,5.15 541.60,10.40"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="3.65" length="3.23" shape="530.80,-0.80 531.20,0.00 530.80,0.80 529.60,1.60"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="535.20,90.40 534.85,87.95 533.80,86.20 532.05,85.15 529.60,84.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" shape="535.20,90.40 535.20,69.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" shape="538.40,90.40 538.40,69.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.26" length="5.01" shape="538.40,90.40 539.11,85.44"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="3.65" length="1.44" shape="538.40,90.40 539.20,89.20"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" speed="9.26" length="14.34" shape="539.11,85.44 539.15,85.15 541.40,81.40 545.15,79.15 550.40,78.40"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" speed="3.65" length="3.23" shape="539.20,89.20 540.00,88.80 540.80,89.20 541.60,90.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="6.51" length="9.03" shape="550.40,84.80 547.95,85.15 546.20,86.20 545.15,87.95 544.80,90.40"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="13.89" length="20.80" shape="550.40,84.80 529.60,84.80"/>
        <lane id=":C1_6_1" index="1" speed="13.89" length="20.80" shape="550.40,81.60 529.60,81.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="9.26" length="5.01" shape="550.40,81.60 545.44,80.89"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="3.65" length="1.44" shape="550.40,81.60 549.20,80.80"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" speed="9.26" length="14.34" shape="545.44,80.89 545.15,80.85 541.40,78.60 539.15,74.85 538.40,69.60"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" speed="3.65" length="3.23" shape="549.20,80.80 548.80,80.00 549.20,79.20 550.40,78.40"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="6.51" length="9.03" shape="544.80,69.60 545.15,72.05 546.20,73.80 547.95,74.85 550.40,75.20"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="13.89" length="20.80" shape="544.80,69.60 544.80,90.40"/>
        <lane id=":C1_11_1" index="1" speed="13.89" length="20.80" shape="541.60,69.60 541.60,90.40"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="9.26" length="5.01" shape="541.60,69.60 540.89,74.56"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="3.65" length="1.44" shape="541.60,69.60 540.80,70.80"/>
    </edge>
    <edge id=":C1_24" function="internal">
        <lane id=":C1_24_0" index="0" speed="9.26" length="14.34" shape="540.89,74.56 540.85,74.85 538.60,78.60 534.85,80.85 529.60,81.60"/>
    </edge>
    <edge id=":C1_25" function="internal">
        <lane id=":C1_25_0" index="0" speed="3.65" length="3.23" shape="540.80,70.80 540.00,71.20 539.20,70.80 538.40,69.60"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="6.51" length="9.03" shape="529.60,75.20 532.05,74.85 533.80,73.80 534.85,72.05 535.20,69.60"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="13.89" length="20.80" shape="529.60,75.20 550.40,75.20"/>
        <lane id=":C1_16_1" index="1" speed="13.89" length="20.80" shape="529.60,78.40 550.40,78.40"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="9.26" length="5.01" shape="529.60,78.40 534.56,79.11"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="3.65" length="1.44" shape="529.60,78.40 530.80,79.20"/>
    </edge>
    <edge id=":C1_26" function="internal">
        <lane id=":C1_26_0" index="0" speed="9.26" length="14.34" shape="534.56,79.11 534.85,79.15 538.60,81.40 540.85,85.15 541.60,90.40"/>
    </edge>
    <edge id=":C1_27" function="internal">
        <lane id=":C1_27_0" index="0" speed="3.65" length="3.23" shape="530.80,79.20 531.20,80.00 530.80,80.80 529.60,81.60"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="535.20,170.40 534.85,167.95 533.80,166.20 532.05,165.15 529.60,164.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" shape="535.20,170.40 535.20,149.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" shape="538.40,170.40 538.40,149.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.26" length="5.01" shape="538.40,170.40 539.11,165.44"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="3.65" length="1.44" shape="538.40,170.40 539.20,169.20"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" speed="9.26" length="14.34" shape="539.11,165.44 539.15,165.15 541.40,161.40 545.15,159.15 550.40,158.40"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" speed="3.65" length="3.23" shape="539.20,169.20 540.00,168.80 540.80,169.20 541.60,170.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="6.51" length="9.03" shape="550.40,164.80 547.95,165.15 546.20,166.20 545.15,167.95 544.80,170.40"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="13.89" length="20.80" shape="550.40,164.80 529.60,164.80"/>
        <lane id=":C2_6_1" index="1" speed="13.89" length="20.80" shape="550.40,161.60 529.60,161.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="9.26" length="5.01" shape="550.40,161.60 545.44,160.89"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="3.65" length="1.44" shape="550.40,161.60 549.20,160.80"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" speed="9.26" length="14.34" shape="545.44,160.89 545.15,160.85 541.40,158.60 539.15,154.85 538.40,149.60"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" speed="3.65" length="3.23" shape="549.20,160.80 548.80,160.00 549.20,159.20 550.40,158.40"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="6.51" length="9.03" shape="544.80,149.60 545.15,152.05 546.20,153.80 547.95,154.85 550.40,155.20"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="13.89" length="20.80" shape="544.80,149.60 544.80,170.40"/>
        <lane id=":C2_11_1" index="1" speed="13.89" length="20.80" shape="541.60,149.60 541.60,170.40"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="9.26" length="5.01" shape="541.60,149.60 540.89,154.56"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="3.65" length="1.44" shape="541.60,149.60 540.80,150.80"/>
    </edge>
    <edge id=":C2_24" function="internal">
        <lane id=":C2_24_0" index="0" speed="9.26" length="14.34" shape="540.89,154.56 540.85,154.85 538.60,158.60 534.85,160.85 529.60,161.60"/>
    </edge>
    <edge id=":C2_25" function="internal">
        <lane id=":C2_25_0" index="0" speed="3.65" length="3.23" shape="540.80,150.80 540.00,151.20 539.20,150.80 538.40,149.60"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="6.51" length="9.03" shape="529.60,155.20 532.05,154.85 533.80,153.80 534.85,152.05 535.20,149.60"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="13.89" length="20.80" shape="529.60,155.20 550.40,155.20"/>
        <lane id=":C2_16_1" index="1" speed="13.89" length="20.80" shape="529.60,158.40 550.40,158.40"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="9.26" length="5.01" shape="529.60,158.40 534.56,159.11"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="3.65" length="1.44" shape="529.60,158.40 530.80,159.20"/>
    </edge>
    <edge id=":C2_26" function="internal">
        <lane id=":C2_26_0" index="0" speed="9.26" length="14.34" shape="534.56,159.11 534.85,159.15 538.60,161.40 540.85,165.15 541.60,170.40"/>
    </edge>
    <edge id=":C2_27" function="internal">
        <lane id=":C2_27_0" index="0" speed="3.65" length="3.23" shape="530.80,159.20 531.20,160.00 530.80,160.80 529.60,161.60"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="535.20,250.40 534.85,247.95 533.80,246.20 532.05,245.15 529.60,244.80"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="20.80" shape="535.20,250.40 535.20,229.60"/>
        <lane id=":C3_1_1" index="1" speed="13.89" length="20.80" shape="538.40,250.40 538.40,229.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="9.26" length="5.01" shape="538.40,250.40 539.11,245.44"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="3.65" length="1.44" shape="538.40,250.40 539.20,249.20"/>
    </edge>
    <edge id=":C3_20" function="internal">
        <lane id=":C3_20_0" index="0" speed="9.26" length="14.34" shape="539.11,245.44 539.15,245.15 541.40,241.40 545.15,239.15 550.40,238.40"/>
    </edge>
    <edge id=":C3_21" function="internal">
        <lane id=":C3_21_0" index="0" speed="3.65" length="3.23" shape="539.20,249.20 540.00,248.80 540.80,249.20 541.60,250.40"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="6.51" length="9.03" shape="550.40,244.80 547.95,245.15 546.20,246.20 545.15,247.95 544.80,250.40"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="13.89" length="20.80" shape="550.40,244.80 529.60,244.80"/>
        <lane id=":C3_6_1" index="1" speed="13.89" length="20.80" shape="550.40,241.60 529.60,241.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="9.26" length="5.01" shape="550.40,241.60 545.44,240.89"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="3.65" length="1.44" shape="550.40,241.60 549.20,240.80"/>
    </edge>
    <edge id=":C3_22" function="internal">
        <lane id=":C3_22_0" index="0" speed="9.26" length="14.34" shape="545.44,240.89 545.15,240.85 541.40,238.60 539.15,234.85 538.40,229.60"/>
    </edge>
    <edge id=":C3_23" function="internal">
        <lane id=":C3_23_0" index="0" speed="3.65" length="3.23" shape="549.20,240.80 548.80,240.00 549.20,239.20 550.40,238.40"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="6.51" length="9.03" shape="544.80,229.60 545.15,232.05 546.20,233.80 547.95,234.85 550.40,235.20"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="13.89" length="20.80" shape="544.80,229.60 544.80,250.40"/>
        <lane id=":C3_11_1" index="1" speed="13.89" length="20.80" shape="541.60,229.60 541.60,250.40"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="9.26" length="5.01" shape="541.60,229.60 540.89,234.56"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="3.65" length="1.44" shape="541.60,229.60 540.80,230.80"/>
    </edge>
    <edge id=":C3_24" function="internal">
        <lane id=":C3_24_0" index="0" speed="9.26" length="14.34" shape="540.89,234.56 540.85,234.85 538.60,238.60 534.85,240.85 529.60,241.60"/>
    </edge>
    <edge id=":C3_25" function="internal">
        <lane id=":C3_25_0" index="0" speed="3.65" length="3.23" shape="540.80,230.80 540.00,231.20 539.20,230.80 538.40,229.60"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="6.51" length="9.03" shape="529.60,235.20 532.05,234.85 533.80,233.80 534.85,232.05 535.20,229.60"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="13.89" length="20.80" shape="529.60,235.20 550.40,235.20"/>
        <lane id=":C3_16_1" index="1" speed="13.89" length="20.80" shape="529.60,238.40 550.40,238.40"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="9.26" length="5.01" shape="529.60,238.40 534.56,239.11"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="3.65" length="1.44" shape="529.60,238.40 530.80,239.20"/>
    </edge>
    <edge id=":C3_26" function="internal">
        <lane id=":C3_26_0" index="0" speed="9.26" length="14.34" shape="534.56,239.11 534.85,239.15 538.60,241.40 540.85,245.15 541.60,250.40"/>
    </edge>
    <edge id=":C3_27" function="internal">
        <lane id=":C3_27_0" index="0" speed="3.65" length="3.23" shape="530.80,239.20 531.20,240.00 530.80,240.80 529.60,241.60"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.51" length="9.03" shape="535.20,330.40 534.85,327.95 533.80,326.20 532.05,325.15 529.60,324.80"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="20.80" shape="535.20,330.40 535.20,309.60"/>
        <lane id=":C4_1_1" index="1" speed="13.89" length="20.80" shape="538.40,330.40 538.40,309.60"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="9.26" length="5.01" shape="538.40,330.40 539.11,325.44"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="3.65" length="1.44" shape="538.40,330.40 539.20,329.20"/>
    </edge>
    <edge id=":C4_20" function="internal">
        <lane id=":C4_20_0" index="0" speed="9.26" length="14.34" shape="539.11,325.44 539.15,325.15 541.40,321.40 545.15,319.15 550.40,318.40"/>
    </edge>
    <edge id=":C4_21" function="internal">
        <lane id=":C4_21_0" index="0" speed="3.65" length="3.23" shape="539.20,329.20 540.00,328.80 540.80,329.20 541.60,330.40"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="6.51" length="9.03" shape="550.40,324.80 547.95,325.15 546.20,326.20 545.15,327.95 544.80,330.40"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="13.89" length="20.80" shape="550.40,324.80 529.60,324.80"/>
        <lane id=":C4_6_1" index="1" speed="13.89" length="20.80" shape="550.40,321.60 529.60,321.60"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="9.26" length="5.01" shape="550.40,321.60 545.44,320.89"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="3.65" length="1.44" shape="550.40,321.60 549.20,320.80"/>
    </edge>
    <edge id=":C4_22" function="internal">
        <lane id=":C4_22_0" index="0" speed="9.26" length="14.34" shape="545.44,320.89 545.15,320.85 541.40,318.60 539.15,314.85 538.40,309.60"/>
    </edge>
    <edge id=":C4_23" function="internal">
        <lane id=":C4_23_0" index="0" speed="3.65" length="3.23" shape="549.20,320.80 548.80,320.00 549.20,319.20 550.40,318.40"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="6.51" length="9.03" shape="544.80,309.60 545.15,312.05 546.20,313.80 547.95,314.85 550.40,315.20"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="13.89" length="20.80" shape="544.80,309.60 544.80,330.40"/>
        <lane id=":C4_11_1" index="1" speed="13.89" length="20.80" shape="541.60,309.60 541.60,330.40"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="9.26" length="5.01" shape="541.60,309.60 540.89,314.56"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="3.65" length="1.44" shape="541.60,309.60 540.80,310.80"/>
    </edge>
    <edge id=":C4_24" function="internal">
        <lane id=":C4_24_0" index="0" speed="9.26" length="14.34" shape="540.89,314.56 540.85,314.85 538.60,318.60 534.85,320.85 529.60,321.60"/>
    </edge>
    <edge id=":C4_25" function="internal">
        <lane id=":C4_25_0" index="0" speed="3.65" length="3.23" shape="540.80,310.80 540.00,311.20 539.20,310.80 538.40,309.60"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="6.51" length="9.03" shape="529.60,315.20 532.05,314.85 533.80,313.80 534.85,312.05 535.20,309.60"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="13.89" length="20.80" shape="529.60,315.20 550.40,315.20"/>
        <lane id=":C4_16_1" index="1" speed="13.89" length="20.80" shape="529.60,318.40 550.40,318.40"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" speed="9.26" length="5.01" shape="529.60,318.40 534.56,319.11"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" speed="3.65" length="1.44" shape="529.60,318.40 530.80,319.20"/>
    </edge>
    <edge id=":C4_26" function="internal">
        <lane id=":C4_26_0" index="0" speed="9.26" length="14.34" shape="534.56,319.11 534.85,319.15 538.60,321.40 540.85,325.15 541.60,330.40"/>
    </edge>
    <edge id=":C4_27" function="internal">
        <lane id=":C4_27_0" index="0" speed="3.65" length="3.23" shape="530.80,319.20 531.20,320.00 530.80,320.80 529.60,321.60"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="6.51" length="9.03" shape="535.20,410.40 534.85,407.95 533.80,406.20 532.05,405.15 529.60,404.80"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="13.89" length="20.80" shape="535.20,410.40 535.20,389.60"/>
        <lane id=":C5_1_1" index="1" speed="13.89" length="20.80" shape="538.40,410.40 538.40,389.60"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="9.26" length="5.01" shape="538.40,410.40 539.11,405.44"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="3.65" length="1.44" shape="538.40,410.40 539.20,409.20"/>
    </edge>
    <edge id=":C5_20" function="internal">
        <lane id=":C5_20_0" index="0" speed="9.26" length="14.34" shape="539.11,405.44 539.15,405.15 541.40,401.40 545.15,399.15 550.40,398.40"/>
    </edge>
    <edge id=":C5_21" function="internal">
        <lane id=":C5_21_0" index="0" speed="3.65" length="3.23" shape="539.20,409.20 540.00,408.80 540.80,409.20 541.60,410.40"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="6.51" length="9.03" shape="550.40,404.80 547.95,405.15 546.20,406.20 545.15,407.95 544.80,410.40"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="13.89" length="20.80" shape="550.40,404.80 529.60,404.80"/>
        <lane id=":C5_6_1" index="1" speed="13.89" length="20.80" shape="550.40,401.60 529.60,401.60"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="9.26" length="5.01" shape="550.40,401.60 545.44,400.89"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="3.65" length="1.44" shape="550.40,401.60 549.20,400.80"/>
    </edge>
    <edge id=":C5_22" function="internal">
        <lane id=":C5_22_0" index="0" speed="9.26" length="14.34" shape="545.44,400.89 545.15,400.85 541.40,398.60 539.15,394.85 538.40,389.60"/>
    </edge>
    <edge id=":C5_23" function="internal">
        <lane id=":C5_23_0" index="0" speed="3.65" length="3.23" shape="549.20,400.80 548.80,400.00 549.20,399.20 550.40,398.40"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" speed="6.51" length="9.03" shape="544.80,389.60 545.15,392.05 546.20,393.80 547.95,394.85 550.40,395.20"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="13.89" length="20.80" shape="544.80,389.60 544.80,410.40"/>
        <lane id=":C5_11_1" index="1" speed="13.89" length="20.80" shape="541.60,389.60 541.60,410.40"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="9.26" length="5.01" shape="541.60,389.60 540.89,394.56"/>
    </edge>
    <edge id=":C5_14" function="internal">
        <lane id=":C5_14_0" index="0" speed="3.65" length="1.44" shape="541.60,389.60 540.80,390.80"/>
    </edge>
    <edge id=":C5_24" function="internal">
        <lane id=":C5_24_0" index="0" speed="9.26" length="14.34" shape="540.89,394.56 540.85,394.85 538.60,398.60 534.85,400.85 529.60,401.60"/>
    </edge>
    <edge id=":C5_25" function="internal">
        <lane id=":C5_25_0" index="0" speed="3.65" length="3.23" shape="540.80,390.80 540.00,391.20 539.20,390.80 538.40,389.60"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" speed="6.51" length="9.03" shape="529.60,395.20 532.05,394.85 533.80,393.80 534.85,392.05 535.20,389.60"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" speed="13.89" length="20.80" shape="529.60,395.20 550.40,395.20"/>
        <lane id=":C5_16_1" index="1" speed="13.89" length="20.80" shape="529.60,398.40 550.40,398.40"/>
    </edge>
    <edge id=":C5_18" function="internal">
        <lane id=":C5_18_0" index="0" speed="9.26" length="5.01" shape="529.60,398.40 534.56,399.11"/>
    </edge>
    <edge id=":C5_19" function="internal">
        <lane id=":C5_19_0" index="0" speed="3.65" length="1.44" shape="529.60,398.40 530.80,399.20"/>
    </edge>
    <edge id=":C5_26" function="internal">
        <lane id=":C5_26_0" index="0" speed="9.26" length="14.34" shape="534.56,399.11 534.85,399.15 538.60,401.40 540.85,405.15 541.60,410.40"/>
    </edge>
    <edge id=":C5_27" function="internal">
        <lane id=":C5_27_0" index="0" speed="3.65" length="3.23" shape="530.80,399.20 531.20,400.00 530.80,400.80 529.60,401.60"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="6.51" length="9.03" shape="535.20,490.40 534.85,487.95 533.80,486.20 532.05,485.15 529.60,484.80"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="13.89" length="20.80" shape="535.20,490.40 535.20,469.60"/>
        <lane id=":C6_1_1" index="1" speed="13.89" length="20.80" shape="538.40,490.40 538.40,469.60"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="9.26" length="5.01" shape="538.40,490.40 539.11,485.44"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="3.65" length="1.44" shape="538.40,490.40 539.20,489.20"/>
    </edge>
    <edge id=":C6_20" function="internal">
        <lane id=":C6_20_0" index="0" speed="9.26" length="14.34" shape="539.11,485.44 539.15,485.15 541.40,481.40 545.15,479.15 550.40,478.40"/>
    </edge>
    <edge id=":C6_21" function="internal">
        <lane id=":C6_21_0" index="0" speed="3.65" length="3.23" shape="539.20,489.20 540.00,488.80 540.80,489.20 541.60,490.40"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" speed="6.51" length="9.03" shape="550.40,484.80 547.95,485.15 546.20,486.20 545.15,487.95 544.80,490.40"/>
    </edge>
    <edge id=":C6_6" function="internal">
        <lane id=":C6_6_0" index="0" speed="13.89" length="20.80" shape="550.40,484.80 529.60,484.80"/>
        <lane id=":C6_6_1" index="1" speed="13.89" length="20.80" shape="550.40,481.60 529.60,481.60"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" speed="9.26" length="5.01" shape="550.40,481.60 545.44,480.89"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" speed="3.65" length="1.44" shape="550.40,481.60 549.20,480.80"/>
    </edge>
    <edge id=":C6_22" function="internal">
        <lane id=":C6_22_0" index="0" speed="9.26" length="14.34" shape="545.44,480.89 545.15,480.85 541.40,478.60 539.15,474.85 538.40,469.60"/>
    </edge>
    <edge id=":C6_23" function="internal">
        <lane id=":C6_23_0" index="0" speed="3.65" length="3.23" shape="549.20,480.80 548.80,480.00 549.20,479.20 550.40,478.40"/>
    </edge>
    <edge id=":C6_10" function="internal">
        <lane id=":C6_10_0" index="0" speed="6.51" length="9.03" shape="544.80,469.60 545.15,472.05 546.20,473.80 547.95,474.85 550.40,475.20"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" speed="13.89" length="20.80" shape="544.80,469.60 544.80,490.40"/>
        <lane id=":C6_11_1" index="1" speed="13.89" length="20.80" shape="541.60,469.60 541.60,490.40"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" speed="9.26" length="5.01" shape="541.60,469.60 540.89,474.56"/>
    </edge>
    <edge id=":C6_14" function="internal">
        <lane id=":C6_14_0" index="0" speed="3.65" length="1.44" shape="541.60,469.60 540.80,470.80"/>
    </edge>
    <edge id=":C6_24" function="internal">
        <lane id=":C6_24_0" index="0" speed="9.26" length="14.34" shape="540.89,474.56 540.85,474.85 538.60,478.60 534.85,480.85 529.60,481.60"/>
    </edge>
    <edge id=":C6_25" function="internal">
        <lane id=":C6_25_0" index="0" speed="3.65" length="3.23" shape="540.80,470.80 540.00,471.20 539.20,470.80 538.40,469.60"/>
    </edge>
    <edge id=":C6_15" function="internal">
        <lane id=":C6_15_0" index="0" speed="6.51" length="9.03" shape="529.60,475.20 532.05,474.85 533.80,473.80 534.85,472.05 535.20,469.60"/>
    </edge>
    <edge id=":C6_16" function="internal">
        <lane id=":C6_16_0" index="0" speed="13.89" length="20.80" shape="529.60,475.20 550.40,475.20"/>
        <lane id=":C6_16_1" index="1" speed="13.89" length="20.80" shape="529.60,478.40 550.40,478.40"/>
    </edge>
    <edge id=":C6_18" function="internal">
        <lane id=":C6_18_0" index="0" speed="9.26" length="5.01" shape="529.60,478.40 534.56,479.11"/>
    </edge>
    <edge id=":C6_19" function="internal">
        <lane id=":C6_19_0" index="0" speed="3.65" length="1.44" shape="529.60,478.40 530.80,479.20"/>
    </edge>
    <edge id=":C6_26" function="internal">
        <lane id=":C6_26_0" index="0" speed="9.26" length="14.34" shape="534.56,479.11 534.85,479.15 538.60,481.40 540.85,485.15 541.60,490.40"/>
    </edge>
    <edge id=":C6_27" function="internal">
        <lane id=":C6_27_0" index="0" speed="3.65" length="3.23" shape="530.80,479.20 531.20,480.00 530.80,480.80 529.60,481.60"/>
    </edge>
    <edge id=":C7_0" function="internal">
        <lane id=":C7_0_0" index="0" speed="13.89" length="20.80" shape="550.40,564.80 529.60,564.80"/>
        <lane id=":C7_0_1" index="1" speed="13.89" length="20.80" shape="550.40,561.60 529.60,561.60"/>
    </edge>
    <edge id=":C7_2" function="internal">
        <lane id=":C7_2_0" index="0" speed="9.26" length="5.01" shape="550.40,561.60 545.44,560.89"/>
    </edge>
    <edge id=":C7_3" function="internal">
        <lane id=":C7_3_0" index="0" speed="3.65" length="1.44" shape="550.40,561.60 549.20,560.80"/>
    </edge>
    <edge id=":C7_12" function="internal">
        <lane id=":C7_12_0" index="0" speed="9.26" length="14.34" shape="545.44,560.89 545.15,560.85 541.40,558.60 539.15,554.85 538.40,549.60"/>
    </edge>
    <edge id=":C7_13" function="internal">
        <lane id=":C7_13_0" index="0" speed="3.65" length="3.23" shape="549.20,560.80 548.80,560.00 549.20,559.20 550.40,558.40"/>
    </edge>
    <edge id=":C7_4" function="internal">
        <lane id=":C7_4_0" index="0" speed="6.51" length="9.03" shape="544.80,549.60 545.15,552.05 546.20,553.80 547.95,554.85 550.40,555.20"/>
        <lane id=":C7_4_1" index="1" speed="8.00" length="14.19" shape="541.60,549.60 542.15,553.45 543.80,556.20 546.55,557.85 550.40,558.40"/>
    </edge>
    <edge id=":C7_6" function="internal">
        <lane id=":C7_6_0" index="0" speed="9.26" length="19.35" shape="541.60,549.60 540.85,554.85 538.60,558.60 534.85,560.85 529.60,561.60"/>
    </edge>
    <edge id=":C7_7" function="internal">
        <lane id=":C7_7_0" index="0" speed="3.65" length="2.34" shape="541.60,549.60 540.80,550.80 540.00,551.20"/>
    </edge>
    <edge id=":C7_14" function="internal">
        <lane id=":C7_14_0" index="0" speed="3.65" length="2.34" shape="540.00,551.20 539.20,550.80 538.40,549.60"/>
    </edge>
    <edge id=":C7_8" function="internal">
        <lane id=":C7_8_0" index="0" speed="6.51" length="9.03" shape="529.60,555.20 532.05,554.85 533.80,553.80 534.85,552.05 535.20,549.60"/>
    </edge>
    <edge id=":C7_9" function="internal">
        <lane id=":C7_9_0" index="0" speed="13.89" length="20.80" shape="529.60,555.20 550.40,555.20"/>
        <lane id=":C7_9_1" index="1" speed="13.89" length="20.80" shape="529.60,558.40 550.40,558.40"/>
    </edge>
    <edge id=":C7_11" function="internal">
        <lane id=":C7_11_0" index="0" speed="3.65" length="1.44" shape="529.60,558.40 530.80,559.20"/>
    </edge>
    <edge id=":C7_15" function="internal">
        <lane id=":C7_15_0" index="0" speed="3.65" length="3.23" shape="530.80,559.20 531.20,560.00 530.80,560.80 529.60,561.60"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="805.20,10.40 804.85,7.95 803.80,6.20 802.05,5.15 799.60,4.80"/>
        <lane id=":D0_0_1" index="1" speed="8.00" length="14.19" shape="808.40,10.40 807.85,6.55 806.20,3.80 803.45,2.15 799.60,1.60"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="9.26" length="19.35" shape="808.40,10.40 809.15,5.15 811.40,1.40 815.15,-0.85 820.40,-1.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="3.65" length="2.34" shape="808.40,10.40 809.20,9.20 810.00,8.80"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" speed="3.65" length="2.34" shape="810.00,8.80 810.80,9.20 811.60,10.40"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="6.51" length="9.03" shape="820.40,4.80 817.95,5.15 816.20,6.20 815.15,7.95 814.80,10.40"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="13.89" length="20.80" shape="820.40,4.80 799.60,4.80"/>
        <lane id=":D0_5_1" index="1" speed="13.89" length="20.80" shape="820.40,1.60 799.60,1.60"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="3.65" length="1.44" shape="820.40,1.60 819.20,0.80"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" speed="3.65" length="3.23" shape="819.20,0.80 818.80,0.00 819.20,-0.80 820.40,-1.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="13.89" length="20.80" shape="799.60,-4.80 820.40,-4.80"/>
        <lane id=":D0_8_1" index="1" speed="13.89" length="20.80" shape="799.60,-1.60 820.40,-1.60"/>
    </edge>
    <edge id=":D0_10" function="internal">
        <lane id=":D0_10_0" index="0" speed="9.26" length="5.01" shape="799.60,-1.60 804.56,-0.89"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="3.65" length="1.44" shape="799.60,-1.60 800.80,-0.80"/>
    </edge>
    <edge id=":D0_14" function="internal">
        <lane id=":D0_14_0" index="0" speed="9.26" length="14.34" shape="804.56,-0.89 804.85,-0.85 808.60,1.40 810.85,5.15 811.60,10.40"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="3.65" length="3.23" shape="800.80,-0.80 801.20,0.00 800.80,0.80 799.60,1.60"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="805.20,90.40 804.85,87.95 803.80,86.20 802.05,85.15 799.60,84.80"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="20.80" shape="805.20,90.40 805.20,69.60"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="20.80" shape="808.40,90.40 808.40,69.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="9.26" length="5.01" shape="808.40,90.40 809.11,85.44"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="3.65" length="1.44" shape="808.40,90.40 809.20,89.20"/>
    </edge>
    <edge id=":D1_20" function="internal">
        <lane id=":D1_20_0" index="0" speed="9.26" length="14.34" shape="809.11,85.44 809.15,85.15 811.40,81.40 815.15,79.15 820.40,78.40"/>
    </edge>
    <edge id=":D1_21" function="internal">
        <lane id=":D1_21_0" index="0" speed="3.65" length="3.23" shape="809.20,89.20 810.00,88.80 810.80,89.20 811.60,90.40"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="6.51" length="9.03" shape="820.40,84.80 817.95,85.15 816.20,86.20 815.15,87.95 814.80,90.40"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="13.89" length="20.80" shape="820.40,84.80 799.60,84.80"/>
        <lane id=":D1_6_1" index="1" speed="13.89" length="20.80" shape="820.40,81.60 799.60,81.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="9.26" length="5.01" shape="820.40,81.60 815.44,80.89"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="3.65" length="1.44" shape="820.40,81.60 819.20,80.80"/>
    </edge>
    <edge id=":D1_22" function="internal">
        <lane id=":D1_22_0" index="0" speed="9.26" length="14.34" shape="815.44,80.89 815.15,80.85 811.40,78.60 809.15,74.85 808.40,69.60"/>
    </edge>
    <edge id=":D1_23" function="internal">
        <lane id=":D1_23_0" index="0" speed="3.65" length="3.23" shape="819.20,80.80 818.80,80.00 819.20,79.20 820.40,78.40"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="6.51" length="9.03" shape="814.80,69.60 815.15,72.05 816.20,73.80 817.95,74.85 820.40,75.20"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="13.89" length="20.80" shape="814.80,69.60 814.80,90.40"/>
        <lane id=":D1_11_1" index="1" speed="13.89" length="20.80" shape="811.60,69.60 811.60,90.40"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="9.26" length="5.01" shape="811.60,69.60 810.89,74.56"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="3.65" length="1.44" shape="811.60,69.60 810.80,70.80"/>
    </edge>
    <edge id=":D1_24" function="internal">
        <lane id=":D1_24_0" index="0" speed="9.26" length="14.34" shape="810.89,74.56 810.85,74.85 808.60,78.60 804.85,80.85 799.60,81.60"/>
    </edge>
    <edge id=":D1_25" function="internal">
        <lane id=":D1_25_0" index="0" speed="3.65" length="3.23" shape="810.80,70.80 810.00,71.20 809.20,70.80 808.40,69.60"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="6.51" length="9.03" shape="799.60,75.20 802.05,74.85 803.80,73.80 804.85,72.05 805.20,69.60"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="13.89" length="20.80" shape="799.60,75.20 820.40,75.20"/>
        <lane id=":D1_16_1" index="1" speed="13.89" length="20.80" shape="799.60,78.40 820.40,78.40"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="9.26" length="5.01" shape="799.60,78.40 804.56,79.11"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="3.65" length="1.44" shape="799.60,78.40 800.80,79.20"/>
    </edge>
    <edge id=":D1_26" function="internal">
        <lane id=":D1_26_0" index="0" speed="9.26" length="14.34" shape="804.56,79.11 804.85,79.15 808.60,81.40 810.85,85.15 811.60,90.40"/>
    </edge>
    <edge id=":D1_27" function="internal">
        <lane id=":D1_27_0" index="0" speed="3.65" length="3.23" shape="800.80,79.20 801.20,80.00 800.80,80.80 799.60,81.60"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="805.20,170.40 804.85,167.95 803.80,166.20 802.05,165.15 799.60,164.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="20.80" shape="805.20,170.40 805.20,149.60"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="20.80" shape="808.40,170.40 808.40,149.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="9.26" length="5.01" shape="808.40,170.40 809.11,165.44"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="3.65" length="1.44" shape="808.40,170.40 809.20,169.20"/>
    </edge>
    <edge id=":D2_20" function="internal">
        <lane id=":D2_20_0" index="0" speed="9.26" length="14.34" shape="809.11,165.44 809.15,165.15 811.40,161.40 815.15,159.15 820.40,158.40"/>
    </edge>
    <edge id=":D2_21" function="internal">
        <lane id=":D2_21_0" index="0" speed="3.65" length="3.23" shape="809.20,169.20 810.00,168.80 810.80,169.20 811.60,170.40"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="6.51" length="9.03" shape="820.40,164.80 817.95,165.15 816.20,166.20 815.15,167.95 814.80,170.40"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="13.89" length="20.80" shape="820.40,164.80 799.60,164.80"/>
        <lane id=":D2_6_1" index="1" speed="13.89" length="20.80" shape="820.40,161.60 799.60,161.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="9.26" length="5.01" shape="820.40,161.60 815.44,160.89"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="3.65" length="1.44" shape="820.40,161.60 819.20,160.80"/>
    </edge>
    <edge id=":D2_22" function="internal">
        <lane id=":D2_22_0" index="0" speed="9.26" length="14.34" shape="815.44,160.89 815.15,160.85 811.40,158.60 809.15,154.85 808.40,149.60"/>
    </edge>
    <edge id=":D2_23" function="internal">
        <lane id=":D2_23_0" index="0" speed="3.65" length="3.23" shape="819.20,160.80 818.80,160.00 819.20,159.20 820.40,158.40"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="6.51" length="9.03" shape="814.80,149.60 815.15,152.05 816.20,153.80 817.95,154.85 820.40,155.20"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="13.89" length="20.80" shape="814.80,149.60 814.80,170.40"/>
        <lane id=":D2_11_1" index="1" speed="13.89" length="20.80" shape="811.60,149.60 811.60,170.40"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="9.26" length="5.01" shape="811.60,149.60 810.89,154.56"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" speed="3.65" length="1.44" shape="811.60,149.60 810.80,150.80"/>
    </edge>
    <edge id=":D2_24" function="internal">
        <lane id=":D2_24_0" index="0" speed="9.26" length="14.34" shape="810.89,154.56 810.85,154.85 808.60,158.60 804.85,160.85 799.60,161.60"/>
    </edge>
    <edge id=":D2_25" function="internal">
        <lane id=":D2_25_0" index="0" speed="3.65" length="3.23" shape="810.80,150.80 810.00,151.20 809.20,150.80 808.40,149.60"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="6.51" length="9.03" shape="799.60,155.20 802.05,154.85 803.80,153.80 804.85,152.05 805.20,149.60"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="13.89" length="20.80" shape="799.60,155.20 820.40,155.20"/>
        <lane id=":D2_16_1" index="1" speed="13.89" length="20.80" shape="799.60,158.40 820.40,158.40"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="9.26" length="5.01" shape="799.60,158.40 804.56,159.11"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" speed="3.65" length="1.44" shape="799.60,158.40 800.80,159.20"/>
    </edge>
    <edge id=":D2_26" function="internal">
        <lane id=":D2_26_0" index="0" speed="9.26" length="14.34" shape="804.56,159.11 804.85,159.15 808.60,161.40 810.85,165.15 811.60,170.40"/>
    </edge>
    <edge id=":D2_27" function="internal">
        <lane id=":D2_27_0" index="0" speed="3.65" length="3.23" shape="800.80,159.20 801.20,160.00 800.80,160.80 799.60,161.60"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="805.20,250.40 804.85,247.95 803.80,246.20 802.05,245.15 799.60,244.80"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="20.80" shape="805.20,250.40 805.20,229.60"/>
        <lane id=":D3_1_1" index="1" speed="13.89" length="20.80" shape="808.40,250.40 808.40,229.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="9.26" length="5.01" shape="808.40,250.40 809.11,245.44"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="3.65" length="1.44" shape="808.40,250.40 809.20,249.20"/>
    </edge>
    <edge id=":D3_20" function="internal">
        <lane id=":D3_20_0" index="0" speed="9.26" length="14.34" shape="809.11,245.44 809.15,245.15 811.40,241.40 815.15,239.15 820.40,238.40"/>
    </edge>
    <edge id=":D3_21" function="internal">
        <lane id=":D3_21_0" index="0" speed="3.65" length="3.23" shape="809.20,249.20 810.00,248.80 810.80,249.20 811.60,250.40"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="6.51" length="9.03" shape="820.40,244.80 817.95,245.15 816.20,246.20 815.15,247.95 814.80,250.40"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="13.89" length="20.80" shape="820.40,244.80 799.60,244.80"/>
        <lane id=":D3_6_1" index="1" speed="13.89" length="20.80" shape="820.40,241.60 799.60,241.60"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="9.26" length="5.01" shape="820.40,241.60 815.44,240.89"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="3.65" length="1.44" shape="820.40,241.60 819.20,240.80"/>
    </edge>
    <edge id=":D3_22" function="internal">
        <lane id=":D3_22_0" index="0" speed="9.26" length="14.34" shape="815.44,240.89 815.15,240.85 811.40,238.60 809.15,234.85 808.40,229.60"/>
    </edge>
    <edge id=":D3_23" function="internal">
        <lane id=":D3_23_0" index="0" speed="3.65" length="3.23" shape="819.20,240.80 818.80,240.00 819.20,239.20 820.40,238.40"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="6.51" length="9.03" shape="814.80,229.60 815.15,232.05 816.20,233.80 817.95,234.85 820.40,235.20"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="13.89" length="20.80" shape="814.80,229.60 814.80,250.40"/>
        <lane id=":D3_11_1" index="1" speed="13.89" length="20.80" shape="811.60,229.60 811.60,250.40"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="9.26" length="5.01" shape="811.60,229.60 810.89,234.56"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" speed="3.65" length="1.44" shape="811.60,229.60 810.80,230.80"/>
    </edge>
    <edge id=":D3_24" function="internal">
        <lane id=":D3_24_0" index="0" speed="9.26" length="14.34" shape="810.89,234.56 810.85,234.85 808.60,238.60 804.85,240.85 799.60,241.60"/>
    </edge>
    <edge id=":D3_25" function="internal">
        <lane id=":D3_25_0" index="0" speed="3.65" length="3.23" shape="810.80,230.80 810.00,231.20 809.20,230.80 808.40,229.60"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="6.51" length="9.03" shape="799.60,235.20 802.05,234.85 803.80,233.80 804.85,232.05 805.20,229.60"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="13.89" length="20.80" shape="799.60,235.20 820.40,235.20"/>
        <lane id=":D3_16_1" index="1" speed="13.89" length="20.80" shape="799.60,238.40 820.40,238.40"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" speed="9.26" length="5.01" shape="799.60,238.40 804.56,239.11"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" speed="3.65" length="1.44" shape="799.60,238.40 800.80,239.20"/>
    </edge>
    <edge id=":D3_26" function="internal">
        <lane id=":D3_26_0" index="0" speed="9.26" length="14.34" shape="804.56,239.11 804.85,239.15 808.60,241.40 810.85,245.15 811.60,250.40"/>
    </edge>
    <edge id=":D3_27" function="internal">
        <lane id=":D3_27_0" index="0" speed="3.65" length="3.23" shape="800.80,239.20 801.20,240.00 800.80,240.80 799.60,241.60"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.51" length="9.03" shape="805.20,330.40 804.85,327.95 803.80,326.20 802.05,325.15 799.60,324.80"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="20.80" shape="805.20,330.40 805.20,309.60"/>
        <lane id=":D4_1_1" index="1" speed="13.89" length="20.80" shape="808.40,330.40 808.40,309.60"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="9.26" length="5.01" shape="808.40,330.40 809.11,325.44"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="3.65" length="1.44" shape="808.40,330.40 809.20,329.20"/>
    </edge>
    <edge id=":D4_20" function="internal">
        <lane id=":D4_20_0" index="0" speed="9.26" length="14.34" shape="809.11,325.44 809.15,325.15 811.40,321.40 815.15,319.15 820.40,318.40"/>
    </edge>
    <edge id=":D4_21" function="internal">
        <lane id=":D4_21_0" index="0" speed="3.65" length="3.23" shape="809.20,329.20 810.00,328.80 810.80,329.20 811.60,330.40"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="6.51" length="9.03" shape="820.40,324.80 817.95,325.15 816.20,326.20 815.15,327.95 814.80,330.40"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="13.89" length="20.80" shape="820.40,324.80 799.60,324.80"/>
        <lane id=":D4_6_1" index="1" speed="13.89" length="20.80" shape="820.40,321.60 799.60,321.60"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="9.26" length="5.01" shape="820.40,321.60 815.44,320.89"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="3.65" length="1.44" shape="820.40,321.60 819.20,320.80"/>
    </edge>
    <edge id=":D4_22" function="internal">
        <lane id=":D4_22_0" index="0" speed="9.26" length="14.34" shape="815.44,320.89 815.15,320.85 811.40,318.60 809.15,314.85 808.40,309.60"/>
    </edge>
    <edge id=":D4_23" function="internal">
        <lane id=":D4_23_0" index="0" speed="3.65" length="3.23" shape="819.20,320.80 818.80,320.00 819.20,319.20 820.40,318.40"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" speed="6.51" length="9.03" shape="814.80,309.60 815.15,312.05 816.20,313.80 817.95,314.85 820.40,315.20"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="13.89" length="20.80" shape="814.80,309.60 814.80,330.40"/>
        <lane id=":D4_11_1" index="1" speed="13.89" length="20.80" shape="811.60,309.60 811.60,330.40"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="9.26" length="5.01" shape="811.60,309.60 810.89,314.56"/>
    </edge>
    <edge id=":D4_14" function="internal">
        <lane id=":D4_14_0" index="0" speed="3.65" length="1.44" shape="811.60,309.60 810.80,310.80"/>
    </edge>
    <edge id=":D4_24" function="internal">
        <lane id=":D4_24_0" index="0" speed="9.26" length="14.34" shape="810.89,314.56 810.85,314.85 808.60,318.60 804.85,320.85 799.60,321.60"/>
    </edge>
    <edge id=":D4_25" function="internal">
        <lane id=":D4_25_0" index="0" speed="3.65" length="3.23" shape="810.80,310.80 810.00,311.20 809.20,310.80 808.40,309.60"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="6.51" length="9.03" shape="799.60,315.20 802.05,314.85 803.80,313.80 804.85,312.05 805.20,309.60"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" speed="13.89" length="20.80" shape="799.60,315.20 820.40,315.20"/>
        <lane id=":D4_16_1" index="1" speed="13.89" length="20.80" shape="799.60,318.40 820.40,318.40"/>
    </edge>
    <edge id=":D4_18" function="internal">
        <lane id=":D4_18_0" index="0" speed="9.26" length="5.01" shape="799.60,318.40 804.56,319.11"/>
    </edge>
    <edge id=":D4_19" function="internal">
        <lane id=":D4_19_0" index="0" speed="3.65" length="1.44" shape="799.60,318.40 800.80,319.20"/>
    </edge>
    <edge id=":D4_26" function="internal">
        <lane id=":D4_26_0" index="0" speed="9.26" length="14.34" shape="804.56,319.11 804.85,319.15 808.60,321.40 810.85,325.15 811.60,330.40"/>
    </edge>
    <edge id=":D4_27" function="internal">
        <lane id=":D4_27_0" index="0" speed="3.65" length="3.23" shape="800.80,319.20 801.20,320.00 800.80,320.80 799.60,321.60"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="6.51" length="9.03" shape="805.20,410.40 804.85,407.95 803.80,406.20 802.05,405.15 799.60,404.80"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="13.89" length="20.80" shape="805.20,410.40 805.20,389.60"/>
        <lane id=":D5_1_1" index="1" speed="13.89" length="20.80" shape="808.40,410.40 808.40,389.60"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="9.26" length="5.01" shape="808.40,410.40 809.11,405.44"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="3.65" length="1.44" shape="808.40,410.40 809.20,409.20"/>
    </edge>
    <edge id=":D5_20" function="internal">
        <lane id=":D5_20_0" index="0" speed="9.26" length="14.34" shape="809.11,405.44 809.15,405.15 811.40,401.40 815.15,399.15 820.40,398.40"/>
    </edge>
    <edge id=":D5_21" function="internal">
        <lane id=":D5_21_0" index="0" speed="3.65" length="3.23" shape="809.20,409.20 810.00,408.80 810.80,409.20 811.60,410.40"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="6.51" length="9.03" shape="820.40,404.80 817.95,405.15 816.20,406.20 815.15,407.95 814.80,410.40"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" speed="13.89" length="20.80" shape="820.40,404.80 799.60,404.80"/>
        <lane id=":D5_6_1" index="1" speed="13.89" length="20.80" shape="820.40,401.60 799.60,401.60"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="9.26" length="5.01" shape="820.40,401.60 815.44,400.89"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="3.65" length="1.44" shape="820.40,401.60 819.20,400.80"/>
    </edge>
    <edge id=":D5_22" function="internal">
        <lane id=":D5_22_0" index="0" speed="9.26" length="14.34" shape="815.44,400.89 815.15,400.85 811.40,398.60 809.15,394.85 808.40,389.60"/>
    </edge>
    <edge id=":D5_23" function="internal">
        <lane id=":D5_23_0" index="0" speed="3.65" length="3.23" shape="819.20,400.80 818.80,400.00 819.20,399.20 820.40,398.40"/>
    </edge>
    <edge id=":D5_10" function="internal">
        <lane id=":D5_10_0" index="0" speed="6.51" length="9.03" shape="814.80,389.60 815.15,392.05 816.20,393.80 817.95,394.85 820.40,395.20"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" speed="13.89" length="20.80" shape="814.80,389.60 814.80,410.40"/>
        <lane id=":D5_11_1" index="1" speed="13.89" length="20.80" shape="811.60,389.60 811.60,410.40"/>
    </edge>
    <edge id=":D5_13" function="internal">
        <lane id=":D5_13_0" index="0" speed="9.26" length="5.01" shape="811.60,389.60 810.89,394.56"/>
    </edge>
    <edge id=":D5_14" function="internal">
        <lane id=":D5_14_0" index="0" speed="3.65" length="1.44" shape="811.60,389.60 810.80,390.80"/>
    </edge>
    <edge id=":D5_24" function="internal">
        <lane id=":D5_24_0" index="0" speed="9.26" length="14.34" shape="810.89,394.56 810.85,394.85 808.60,398.60 804.85,400.85 799.60,401.60"/>
    </edge>
    <edge id=":D5_25" function="internal">
        <lane id=":D5_25_0" index="0" speed="3.65" length="3.23" shape="810.80,390.80 810.00,391.20 809.20,390.80 808.40,389.60"/>
    </edge>
    <edge id=":D5_15" function="internal">
        <lane id=":D5_15_0" index="0" speed="6.51" length="9.03" shape="799.60,395.20 802.05,394.85 803.80,393.80 804.85,392.05 805.20,389.60"/>
    </edge>
    <edge id=":D5_16" function="internal">
        <lane id=":D5_16_0" index="0" speed="13.89" length="20.80" shape="799.60,395.20 820.40,395.20"/>
        <lane id=":D5_16_1" index="1" speed="13.89" length="20.80" shape="799.60,398.40 820.40,398.40"/>
    </edge>
    <edge id=":D5_18" function="internal">
        <lane id=":D5_18_0" index="0" speed="9.26" length="5.01" shape="799.60,398.40 804.56,399.11"/>
    </edge>
    <edge id=":D5_19" function="internal">
        <lane id=":D5_19_0" index="0" speed="3.65" length="1.44" shape="799.60,398.40 800.80,399.20"/>
    </edge>
    <edge id=":D5_26" function="internal">
        <lane id=":D5_26_0" index="0" speed="9.26" length="14.34" shape="804.56,399.11 804.85,399.15 808.60,401.40 810.85,405.15 811.60,410.40"/>
    </edge>
    <edge id=":D5_27" function="internal">
        <lane id=":D5_27_0" index="0" speed="3.65" length="3.23" shape="800.80,399.20 801.20,400.00 800.80,400.80 799.60,401.60"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="6.51" length="9.03" shape="805.20,490.40 804.85,487.95 803.80,486.20 802.05,485.15 799.60,484.80"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="13.89" length="20.80" shape="805.20,490.40 805.20,469.60"/>
        <lane id=":D6_1_1" index="1" speed="13.89" length="20.80" shape="808.40,490.40 808.40,469.60"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="9.26" length="5.01" shape="808.40,490.40 809.11,485.44"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" speed="3.65" length="1.44" shape="808.40,490.40 809.20,489.20"/>
    </edge>
    <edge id=":D6_20" function="internal">
        <lane id=":D6_20_0" index="0" speed="9.26" length="14.34" shape="809.11,485.44 809.15,485.15 811.40,481.40 815.15,479.15 820.40,478.40"/>
    </edge>
    <edge id=":D6_21" function="internal">
        <lane id=":D6_21_0" index="0" speed="3.65" length="3.23" shape="809.20,489.20 810.00,488.80 810.80,489.20 811.60,490.40"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" speed="6.51" length="9.03" shape="820.40,484.80 817.95,485.15 816.20,486.20 815.15,487.95 814.80,490.40"/>
    </edge>
    <edge id=":D6_6" function="internal">
        <lane id=":D6_6_0" index="0" speed="13.89" length="20.80" shape="820.40,484.80 799.60,484.80"/>
        <lane id=":D6_6_1" index="1" speed="13.89" length="20.80" shape="820.40,481.60 799.60,481.60"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" speed="9.26" length="5.01" shape="820.40,481.60 815.44,480.89"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" speed="3.65" length="1.44" shape="820.40,481.60 819.20,480.80"/>
    </edge>
    <edge id=":D6_22" function="internal">
        <lane id=":D6_22_0" index="0" speed="9.26" length="14.34" shape="815.44,480.89 815.15,480.85 811.40,478.60 809.15,474.85 808.40,469.60"/>
    </edge>
    <edge id=":D6_23" function="internal">
        <lane id=":D6_23_0" index="0" speed="3.65" length="3.23" shape="819.20,480.80 818.80,480.00 819.20,479.20 820.40,478.40"/>
    </edge>
    <edge id=":D6_10" function="internal">
        <lane id=":D6_10_0" index="0" speed="6.51" length="9.03" shape="814.80,469.60 815.15,472.05 816.20,473.80 817.95,474.85 820.40,475.20"/>
    </edge>
    <edge id=":D6_11" function="internal">
        <lane id=":D6_11_0" index="0" speed="13.89" length="20.80" shape="814.80,469.60 814.80,490.40"/>
        <lane id=":D6_11_1" index="1" speed="13.89" length="20.80" shape="811.60,469.60 811.60,490.40"/>
    </edge>
    <edge id=":D6_13" function="internal">
        <lane id=":D6_13_0" index="0" speed="9.26" length="5.01" shape="811.60,469.60 810.89,474.56"/>
    </edge>
    <edge id=":D6_14" function="internal">
        <lane id=":D6_14_0" index="0" speed="3.65" length="1.44" shape="811.60,469.60 810.80,470.80"/>
    </edge>
    <edge id=":D6_24" function="internal">
        <lane id=":D6_24_0" index="0" speed="9.26" length="14.34" shape="810.89,474.56 810.85,474.85 808.60,478.60 804.85,480.85 799.60,481.60"/>
    </edge>
    <edge id=":D6_25" function="internal">
        <lane id=":D6_25_0" index="0" speed="3.65" length="3.23" shape="810.80,470.80 810.00,471.20 809.20,470.80 808.40,469.60"/>
    </edge>
    <edge id=":D6_15" function="internal">
        <lane id=":D6_15_0" index="0" speed="6.51" length="9.03" shape="799.60,475.20 802.05,474.85 803.80,473.80 804.85,472.05 805.20,469.60"/>
    </edge>
    <edge id=":D6_16" function="internal">
        <lane id=":D6_16_0" index="0" speed="13.89" length="20.80" shape="799.60,475.20 820.40,475.20"/>
        <lane id=":D6_16_1" index="1" speed="13.89" length="20.80" shape="799.60,478.40 820.40,478.40"/>
    </edge>
    <edge id=":D6_18" function="internal">
        <lane id=":D6_18_0" index="0" speed="9.26" length="5.01" shape="799.60,478.40 804.56,479.11"/>
    </edge>
    <edge id=":D6_19" function="internal">
        <lane id=":D6_19_0" index="0" speed="3.65" length="1.44" shape="799.60,478.40 800.80,479.20"/>
    </edge>
    <edge id=":D6_26" function="internal">
        <lane id=":D6_26_0" index="0" speed="9.26" length="14.34" shape="804.56,479.11 804.85,479.15 808.60,481.40 810.85,485.15 811.60,490.40"/>
    </edge>
    <edge id=":D6_27" function="internal">
        <lane id=":D6_27_0" index="0" speed="3.65" length="3.23" shape="800.80,479.20 801.20,480.00 800.80,480.80 799.60,481.60"/>
    </edge>
    <edge id=":D7_0" function="internal">
        <lane id=":D7_0_0" index="0" speed="13.89" length="20.80" shape="820.40,564.80 799.60,564.80"/>
        <lane id=":D7_0_1" index="1" speed="13.89" length="20.80" shape="820.40,561.60 799.60,561.60"/>
    </edge>
    <edge id=":D7_2" function="internal">
        <lane id=":D7_2_0" index="0" speed="9.26" length="5.01" shape="820.40,561.60 815.44,560.89"/>
    </edge>
    <edge id=":D7_3" function="internal">
        <lane id=":D7_3_0" index="0" speed="3.65" length="1.44" shape="820.40,561.60 819.20,560.80"/>
    </edge>
    <edge id=":D7_12" function="internal">
        <lane id=":D7_12_0" index="0" speed="9.26" length="14.34" shape="815.44,560.89 815.15,560.85 811.40,558.60 809.15,554.85 808.40,549.60"/>
    </edge>
    <edge id=":D7_13" function="internal">
        <lane id=":D7_13_0" index="0" speed="3.65" length="3.23" shape="819.20,560.80 818.80,560.00 819.20,559.20 820.40,558.40"/>
    </edge>
    <edge id=":D7_4" function="internal">
        <lane id=":D7_4_0" index="0" speed="6.51" length="9.03" shape="814.80,549.60 815.15,552.05 816.20,553.80 817.95,554.85 820.40,555.20"/>
        <lane id=":D7_4_1" index="1" speed="8.00" length="14.19" shape="811.60,549.60 812.15,553.45 813.80,556.20 816.55,557.85 820.40,558.40"/>
    </edge>
    <edge id=":D7_6" function="internal">
        <lane id=":D7_6_0" index="0" speed="9.26" length="19.35" shape="811.60,549.60 810.85,554.85 808.60,558.60 804.85,560.85 799.60,561.60"/>
    </edge>
    <edge id=":D7_7" function="internal">
        <lane id=":D7_7_0" index="0" speed="3.65" length="2.34" shape="811.60,549.60 810.80,550.80 810.00,551.20"/>
    </edge>
    <edge id=":D7_14" function="internal">
        <lane id=":D7_14_0" index="0" speed="3.65" length="2.34" shape="810.00,551.20 809.20,550.80 808.40,549.60"/>
    </edge>
    <edge id=":D7_8" function="internal">
        <lane id=":D7_8_0" index="0" speed="6.51" length="9.03" shape="799.60,555.20 802.05,554.85 803.80,553.80 804.85,552.05 805.20,549.60"/>
    </edge>
    <edge id=":D7_9" function="internal">
        <lane id=":D7_9_0" index="0" speed="13.89" length="20.80" shape="799.60,555.20 820.40,555.20"/>
        <lane id=":D7_9_1" index="1" speed="13.89" length="20.80" shape="799.60,558.40 820.40,558.40"/>
    </edge>
    <edge id=":D7_11" function="internal">
        <lane id=":D7_11_0" index="0" speed="3.65" length="1.44" shape="799.60,558.40 800.80,559.20"/>
    </edge>
    <edge id=":D7_15" function="internal">
        <lane id=":D7_15_0" index="0" speed="3.65" length="3.23" shape="800.80,559.20 801.20,560.00 800.80,560.80 799.60,561.60"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="3.90" length="2.58" shape="1075.20,6.40 1075.10,5.70 1074.80,5.20 1074.30,4.90 1073.60,4.80"/>
        <lane id=":E0_0_1" index="1" speed="6.08" length="7.74" shape="1078.40,6.40 1078.10,4.30 1077.20,2.80 1075.70,1.90 1073.60,1.60"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" speed="8.96" length="18.06" shape="1073.60,-4.80 1078.50,-4.10 1082.00,-2.00 1084.10,1.50 1084.80,6.40"/>
        <lane id=":E0_2_1" index="1" speed="7.66" length="12.90" shape="1073.60,-1.60 1077.10,-1.10 1079.60,0.40 1081.10,2.90 1081.60,6.40"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" shape="1075.20,90.40 1074.85,87.95 1073.80,86.20 1072.05,85.15 1069.60,84.80"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="20.80" shape="1075.20,90.40 1075.20,69.60"/>
        <lane id=":E1_1_1" index="1" speed="13.89" length="20.80" shape="1078.40,90.40 1078.40,69.60"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="3.65" length="1.44" shape="1078.40,90.40 1079.20,89.20"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="3.65" length="3.23" shape="1079.20,89.20 1080.00,88.80 1080.80,89.20 1081.60,90.40"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="13.89" length="20.80" shape="1084.80,69.60 1084.80,90.40"/>
        <lane id=":E1_4_1" index="1" speed="13.89" length="20.80" shape="1081.60,69.60 1081.60,90.40"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="9.26" length="5.01" shape="1081.60,69.60 1080.89,74.56"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="3.65" length="1.44" shape="1081.60,69.60 1080.80,70.80"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="9.26" length="14.34" shape="1080.89,74.56 1080.85,74.85 1078.60,78.60 1074.85,80.85 1069.60,81.60"/>
    </edge>
    <edge id=":E1_14" function="internal">
        <lane id=":E1_14_0" index="0" speed="3.65" length="3.23" shape="1080.80,70.80 1080.00,71.20 1079.20,70.80 1078.40,69.60"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="6.51" length="9.03" shape="1069.60,75.20 1072.05,74.85 1073.80,73.80 1074.85,72.05 1075.20,69.60"/>
        <lane id=":E1_8_1" index="1" speed="8.00" length="14.19" shape="1069.60,78.40 1073.45,77.85 1076.20,76.20 1077.85,73.45 1078.40,69.60"/>
    </edge>
    <edge id=":E1_10" function="internal">
        <lane id=":E1_10_0" index="0" speed="9.26" length="19.35" shape="1069.60,78.40 1074.85,79.15 1078.60,81.40 1080.85,85.15 1081.60,90.40"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="3.65" length="2.34" shape="1069.60,78.40 1070.80,79.20 1071.20,80.00"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="3.65" length="2.34" shape="1071.20,80.00 1070.80,80.80 1069.60,81.60"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" shape="1075.20,170.40 1074.85,167.95 1073.80,166.20 1072.05,165.15 1069.60,164.80"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="20.80" shape="1075.20,170.40 1075.20,149.60"/>
        <lane id=":E2_1_1" index="1" speed="13.89" length="20.80" shape="1078.40,170.40 1078.40,149.60"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="3.65" length="1.44" shape="1078.40,170.40 1079.20,169.20"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="3.65" length="3.23" shape="1079.20,169.20 1080.00,168.80 1080.80,169.20 1081.60,170.40"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="13.89" length="20.80" shape="1084.80,149.60 1084.80,170.40"/>
        <lane id=":E2_4_1" index="1" speed="13.89" length="20.80" shape="1081.60,149.60 1081.60,170.40"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="9.26" length="5.01" shape="1081.60,149.60 1080.89,154.56"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="3.65" length="1.44" shape="1081.60,149.60 1080.80,150.80"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="9.26" length="14.34" shape="1080.89,154.56 1080.85,154.85 1078.60,158.60 1074.85,160.85 1069.60,161.60"/>
    </edge>
    <edge id=":E2_14" function="internal">
        <lane id=":E2_14_0" index="0" speed="3.65" length="3.23" shape="1080.80,150.80 1080.00,151.20 1079.20,150.80 1078.40,149.60"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="6.51" length="9.03" shape="1069.60,155.20 1072.05,154.85 1073.80,153.80 1074.85,152.05 1075.20,149.60"/>
        <lane id=":E2_8_1" index="1" speed="8.00" length="14.19" shape="1069.60,158.40 1073.45,157.85 1076.20,156.20 1077.85,153.45 1078.40,149.60"/>
    </edge>
    <edge id=":E2_10" function="internal">
        <lane id=":E2_10_0" index="0" speed="9.26" length="19.35" shape="1069.60,158.40 1074.85,159.15 1078.60,161.40 1080.85,165.15 1081.60,170.40"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="3.65" length="2.34" shape="1069.60,158.40 1070.80,159.20 1071.20,160.00"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="3.65" length="2.34" shape="1071.20,160.00 1070.80,160.80 1069.60,161.60"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" shape="1075.20,250.40 1074.85,247.95 1073.80,246.20 1072.05,245.15 1069.60,244.80"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="20.80" shape="1075.20,250.40 1075.20,229.60"/>
        <lane id=":E3_1_1" index="1" speed="13.89" length="20.80" shape="1078.40,250.40 1078.40,229.60"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="3.65" length="1.44" shape="1078.40,250.40 1079.20,249.20"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" speed="3.65" length="3.23" shape="1079.20,249.20 1080.00,248.80 1080.80,249.20 1081.60,250.40"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="13.89" length="20.80" shape="1084.80,229.60 1084.80,250.40"/>
        <lane id=":E3_4_1" index="1" speed="13.89" length="20.80" shape="1081.60,229.60 1081.60,250.40"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="9.26" length="5.01" shape="1081.60,229.60 1080.89,234.56"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" speed="3.65" length="1.44" shape="1081.60,229.60 1080.80,230.80"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="9.26" length="14.34" shape="1080.89,234.56 1080.85,234.85 1078.60,238.60 1074.85,240.85 1069.60,241.60"/>
    </edge>
    <edge id=":E3_14" function="internal">
        <lane id=":E3_14_0" index="0" speed="3.65" length="3.23" shape="1080.80,230.80 1080.00,231.20 1079.20,230.80 1078.40,229.60"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="6.51" length="9.03" shape="1069.60,235.20 1072.05,234.85 1073.80,233.80 1074.85,232.05 1075.20,229.60"/>
        <lane id=":E3_8_1" index="1" speed="8.00" length="14.19" shape="1069.60,238.40 1073.45,237.85 1076.20,236.20 1077.85,233.45 1078.40,229.60"/>
    </edge>
    <edge id=":E3_10" function="internal">
        <lane id=":E3_10_0" index="0" speed="9.26" length="19.35" shape="1069.60,238.40 1074.85,239.15 1078.60,241.40 1080.85,245.15 1081.60,250.40"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="3.65" length="2.34" shape="1069.60,238.40 1070.80,239.20 1071.20,240.00"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" speed="3.65" length="2.34" shape="1071.20,240.00 1070.80,240.80 1069.60,241.60"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.51" length="9.03" shape="1075.20,330.40 1074.85,327.95 1073.80,326.20 1072.05,325.15 1069.60,324.80"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.89" length="20.80" shape="1075.20,330.40 1075.20,309.60"/>
        <lane id=":E4_1_1" index="1" speed="13.89" length="20.80" shape="1078.40,330.40 1078.40,309.60"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="3.65" length="1.44" shape="1078.40,330.40 1079.20,329.20"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" speed="3.65" length="3.23" shape="1079.20,329.20 1080.00,328.80 1080.80,329.20 1081.60,330.40"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="13.89" length="20.80" shape="1084.80,309.60 1084.80,330.40"/>
        <lane id=":E4_4_1" index="1" speed="13.89" length="20.80" shape="1081.60,309.60 1081.60,330.40"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" speed="9.26" length="5.01" shape="1081.60,309.60 1080.89,314.56"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="3.65" length="1.44" shape="1081.60,309.60 1080.80,310.80"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="9.26" length="14.34" shape="1080.89,314.56 1080.85,314.85 1078.60,318.60 1074.85,320.85 1069.60,321.60"/>
    </edge>
    <edge id=":E4_14" function="internal">
        <lane id=":E4_14_0" index="0" speed="3.65" length="3.23" shape="1080.80,310.80 1080.00,311.20 1079.20,310.80 1078.40,309.60"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="6.51" length="9.03" shape="1069.60,315.20 1072.05,314.85 1073.80,313.80 1074.85,312.05 1075.20,309.60"/>
        <lane id=":E4_8_1" index="1" speed="8.00" length="14.19" shape="1069.60,318.40 1073.45,317.85 1076.20,316.20 1077.85,313.45 1078.40,309.60"/>
    </edge>
    <edge id=":E4_10" function="internal">
        <lane id=":E4_10_0" index="0" speed="9.26" length="19.35" shape="1069.60,318.40 1074.85,319.15 1078.60,321.40 1080.85,325.15 1081.60,330.40"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="3.65" length="2.34" shape="1069.60,318.40 1070.80,319.20 1071.20,320.00"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" speed="3.65" length="2.34" shape="1071.20,320.00 1070.80,320.80 1069.60,321.60"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" speed="6.51" length="9.03" shape="1075.20,410.40 1074.85,407.95 1073.80,406.20 1072.05,405.15 1069.60,404.80"/>
    </edge>
    <edge id=":E5_1" function="internal">
        <lane id=":E5_1_0" index="0" speed="13.89" length="20.80" shape="1075.20,410.40 1075.20,389.60"/>
        <lane id=":E5_1_1" index="1" speed="13.89" length="20.80" shape="1078.40,410.40 1078.40,389.60"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" speed="3.65" length="1.44" shape="1078.40,410.40 1079.20,409.20"/>
    </edge>
    <edge id=":E5_12" function="internal">
        <lane id=":E5_12_0" index="0" speed="3.65" length="3.23" shape="1079.20,409.20 1080.00,408.80 1080.80,409.20 1081.60,410.40"/>
    </edge>
    <edge id=":E5_4" function="internal">
        <lane id=":E5_4_0" index="0" speed="13.89" length="20.80" shape="1084.80,389.60 1084.80,410.40"/>
        <lane id=":E5_4_1" index="1" speed="13.89" length="20.80" shape="1081.60,389.60 1081.60,410.40"/>
    </edge>
    <edge id=":E5_6" function="internal">
        <lane id=":E5_6_0" index="0" speed="9.26" length="5.01" shape="1081.60,389.60 1080.89,394.56"/>
    </edge>
    <edge id=":E5_7" function="internal">
        <lane id=":E5_7_0" index="0" speed="3.65" length="1.44" shape="1081.60,389.60 1080.80,390.80"/>
    </edge>
    <edge id=":E5_13" function="internal">
        <lane id=":E5_13_0" index="0" speed="9.26" length="14.34" shape="1080.89,394.56 1080.85,394.85 1078.60,398.60 1074.85,400.85 1069.60,401.60"/>
    </edge>
    <edge id=":E5_14" function="internal">
        <lane id=":E5_14_0" index="0" speed="3.65" length="3.23" shape="1080.80,390.80 1080.00,391.20 1079.20,390.80 1078.40,389.60"/>
    </edge>
    <edge id=":E5_8" function="internal">
        <lane id=":E5_8_0" index="0" speed="6.51" length="9.03" shape="1069.60,395.20 1072.05,394.85 1073.80,393.80 1074.85,392.05 1075.20,389.60"/>
        <lane id=":E5_8_1" index="1" speed="8.00" length="14.19" shape="1069.60,398.40 1073.45,397.85 1076.20,396.20 1077.85,393.45 1078.40,389.60"/>
    </edge>
    <edge id=":E5_10" function="internal">
        <lane id=":E5_10_0" index="0" speed="9.26" length="19.35" shape="1069.60,398.40 1074.85,399.15 1078.60,401.40 1080.85,405.15 1081.60,410.40"/>
    </edge>
    <edge id=":E5_11" function="internal">
        <lane id=":E5_11_0" index="0" speed="3.65" length="2.34" shape="1069.60,398.40 1070.80,399.20 1071.20,400.00"/>
    </edge>
    <edge id=":E5_15" function="internal">
        <lane id=":E5_15_0" index="0" speed="3.65" length="2.34" shape="1071.20,400.00 1070.80,400.80 1069.60,401.60"/>
    </edge>
    <edge id=":E6_0" function="internal">
        <lane id=":E6_0_0" index="0" speed="6.51" length="9.03" shape="1075.20,490.40 1074.85,487.95 1073.80,486.20 1072.05,485.15 1069.60,484.80"/>
    </edge>
    <edge id=":E6_1" function="internal">
        <lane id=":E6_1_0" index="0" speed="13.89" length="20.80" shape="1075.20,490.40 1075.20,469.60"/>
        <lane id=":E6_1_1" index="1" speed="13.89" length="20.80" shape="1078.40,490.40 1078.40,469.60"/>
    </edge>
    <edge id=":E6_3" function="internal">
        <lane id=":E6_3_0" index="0" speed="3.65" length="1.44" shape="1078.40,490.40 1079.20,489.20"/>
    </edge>
    <edge id=":E6_12" function="internal">
        <lane id=":E6_12_0" index="0" speed="3.65" length="3.23" shape="1079.20,489.20 1080.00,488.80 1080.80,489.20 1081.60,490.40"/>
    </edge>
    <edge id=":E6_4" function="internal">
        <lane id=":E6_4_0" index="0" speed="13.89" length="20.80" shape="1084.80,469.60 1084.80,490.40"/>
        <lane id=":E6_4_1" index="1" speed="13.89" length="20.80" shape="1081.60,469.60 1081.60,490.40"/>
    </edge>
    <edge id=":E6_6" function="internal">
        <lane id=":E6_6_0" index="0" speed="9.26" length="5.01" shape="1081.60,469.60 1080.89,474.56"/>
    </edge>
    <edge id=":E6_7" function="internal">
        <lane id=":E6_7_0" index="0" speed="3.65" length="1.44" shape="1081.60,469.60 1080.80,470.80"/>
    </edge>
    <edge id=":E6_13" function="internal">
        <lane id=":E6_13_0" index="0" speed="9.26" length="14.34" shape="1080.89,474.56 1080.85,474.85 1078.60,478.60 1074.85,480.85 1069.60,481.60"/>
    </edge>
    <edge id=":E6_14" function="internal">
        <lane id=":E6_14_0" index="0" speed="3.65" length="3.23" shape="1080.80,470.80 1080.00,471.20 1079.20,470.80 1078.40,469.60"/>
    </edge>
    <edge id=":E6_8" function="internal">
        <lane id=":E6_8_0" index="0" speed="6.51" length="9.03" shape="1069.60,475.20 1072.05,474.85 1073.80,473.80 1074.85,472.05 1075.20,469.60"/>
        <lane id=":E6_8_1" index="1" speed="8.00" length="14.19" shape="1069.60,478.40 1073.45,477.85 1076.20,476.20 1077.85,473.45 1078.40,469.60"/>
    </edge>
    <edge id=":E6_10" function="internal">
        <lane id=":E6_10_0" index="0" speed="9.26" length="19.35" shape="1069.60,478.40 1074.85,479.15 1078.60,481.40 1080.85,485.15 1081.60,490.40"/>
    </edge>
    <edge id=":E6_11" function="internal">
        <lane id=":E6_11_0" index="0" speed="3.65" length="2.34" shape="1069.60,478.40 1070.80,479.20 1071.20,480.00"/>
    </edge>
    <edge id=":E6_15" function="internal">
        <lane id=":E6_15_0" index="0" speed="3.65" length="2.34" shape="1071.20,480.00 1070.80,480.80 1069.60,481.60"/>
    </edge>
    <edge id=":E7_0" function="internal">
        <lane id=":E7_0_0" index="0" speed="8.96" length="18.06" shape="1084.80,553.60 1084.10,558.50 1082.00,562.00 1078.50,564.10 1073.60,564.80"/>
        <lane id=":E7_0_1" index="1" speed="7.66" length="12.90" shape="1081.60,553.60 1081.10,557.10 1079.60,559.60 1077.10,561.10 1073.60,561.60"/>
    </edge>
    <edge id=":E7_2" function="internal">
        <lane id=":E7_2_0" index="0" speed="3.90" length="2.58" shape="1073.60,555.20 1074.30,555.10 1074.80,554.80 1075.10,554.30 1075.20,553.60"/>
        <lane id=":E7_2_1" index="1" speed="6.08" length="7.74" shape="1073.60,558.40 1075.70,558.10 1077.20,557.20 1078.10,555.70 1078.40,553.60"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="63.20" shape="4.80,6.40 4.80,69.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="63.20" shape="1.60,6.40 1.60,69.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="253.20" shape="6.40,-4.80 259.60,-4.80"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="253.20" shape="6.40,-1.60 259.60,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="63.20" shape="-4.80,69.60 -4.80,6.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="63.20" shape="-1.60,69.60 -1.60,6.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="59.20" shape="4.80,90.40 4.80,149.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="59.20" shape="1.60,90.40 1.60,149.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="249.20" shape="10.40,75.20 259.60,75.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="249.20" shape="10.40,78.40 259.60,78.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="59.20" shape="-4.80,149.60 -4.80,90.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="59.20" shape="-1.60,149.60 -1.60,90.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="59.20" shape="4.80,170.40 4.80,229.60"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="59.20" shape="1.60,170.40 1.60,229.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="249.20" shape="10.40,155.20 259.60,155.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="249.20" shape="10.40,158.40 259.60,158.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="59.20" shape="-4.80,229.60 -4.80,170.40"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="59.20" shape="-1.60,229.60 -1.60,170.40"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="13.89" length="59.20" shape="4.80,250.40 4.80,309.60"/>
        <lane id="A3A4_1" index="1" speed="13.89" length="59.20" shape="1.60,250.40 1.60,309.60"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="249.20" shape="10.40,235.20 259.60,235.20"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="249.20" shape="10.40,238.40 259.60,238.40"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" speed="13.89" length="59.20" shape="-4.80,309.60 -4.80,250.40"/>
        <lane id="A4A3_1" index="1" speed="13.89" length="59.20" shape="-1.60,309.60 -1.60,250.40"/>
    </edge>
    <edge id="A4A5" from="A4" to="A5" priority="-1">
        <lane id="A4A5_0" index="0" speed="13.89" length="59.20" shape="4.80,330.40 4.80,389.60"/>
        <lane id="A4A5_1" index="1" speed="13.89" length="59.20" shape="1.60,330.40 1.60,389.60"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="13.89" length="249.20" shape="10.40,315.20 259.60,315.20"/>
        <lane id="A4B4_1" index="1" speed="13.89" length="249.20" shape="10.40,318.40 259.60,318.40"/>
    </edge>
    <edge id="A5A4" from="A5" to="A4" priority="-1">
        <lane id="A5A4_0" index="0" speed="13.89" length="59.20" shape="-4.80,389.60 -4.80,330.40"/>
        <lane id="A5A4_1" index="1" speed="13.89" length="59.20" shape="-1.60,389.60 -1.60,330.40"/>
    </edge>
    <edge id="A5A6" from="A5" to="A6" priority="-1">
        <lane id="A5A6_0" index="0" speed="13.89" length="59.20" shape="4.80,410.40 4.80,469.60"/>
        <lane id="A5A6_1" index="1" speed="13.89" length="59.20" shape="1.60,410.40 1.60,469.60"/>
    </edge>
    <edge id="A5B5" from="A5" to="B5" priority="-1">
        <lane id="A5B5_0" index="0" speed="13.89" length="249.20" shape="10.40,395.20 259.60,395.20"/>
        <lane id="A5B5_1" index="1" speed="13.89" length="249.20" shape="10.40,398.40 259.60,398.40"/>
    </edge>
    <edge id="A6A5" from="A6" to="A5" priority="-1">
        <lane id="A6A5_0" index="0" speed="13.89" length="59.20" shape="-4.80,469.60 -4.80,410.40"/>
        <lane id="A6A5_1" index="1" speed="13.89" length="59.20" shape="-1.60,469.60 -1.60,410.40"/>
    </edge>
    <edge id="A6A7" from="A6" to="A7" priority="-1">
        <lane id="A6A7_0" index="0" speed="13.89" length="63.20" shape="4.80,490.40 4.80,553.60"/>
        <lane id="A6A7_1" index="1" speed="13.89" length="63.20" shape="1.60,490.40 1.60,553.60"/>
    </edge>
    <edge id="A6B6" from="A6" to="B6" priority="-1">
        <lane id="A6B6_0" index="0" speed="13.89" length="249.20" shape="10.40,475.20 259.60,475.20"/>
        <lane id="A6B6_1" index="1" speed="13.89" length="249.20" shape="10.40,478.40 259.60,478.40"/>
    </edge>
    <edge id="A7A6" from="A7" to="A6" priority="-1">
        <lane id="A7A6_0" index="0" speed="13.89" length="63.20" shape="-4.80,553.60 -4.80,490.40"/>
        <lane id="A7A6_1" index="1" speed="13.89" length="63.20" shape="-1.60,553.60 -1.60,490.40"/>
    </edge>
    <edge id="A7B7" from="A7" to="B7" priority="-1">
        <lane id="A7B7_0" index="0" speed="13.89" length="253.20" shape="6.40,555.20 259.60,555.20"/>
        <lane id="A7B7_1" index="1" speed="13.89" length="253.20" shape="6.40,558.40 259.60,558.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="253.20" shape="259.60,4.80 6.40,4.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="253.20" shape="259.60,1.60 6.40,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="59.20" shape="274.80,10.40 274.80,69.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="59.20" shape="271.60,10.40 271.60,69.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="249.20" shape="280.40,-4.80 529.60,-4.80"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="249.20" shape="280.40,-1.60 529.60,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="249.20" shape="259.60,84.80 10.40,84.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="249.20" shape="259.60,81.60 10.40,81.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="59.20" shape="265.20,69.60 265.20,10.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="59.20" shape="268.40,69.60 268.40,10.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="59.20" shape="274.80,90.40 274.80,149.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="59.20" shape="271.60,90.40 271.60,149.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="249.20" shape="280.40,75.20 529.60,75.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="249.20" shape="280.40,78.40 529.60,78.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="249.20" shape="259.60,164.80 10.40,164.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="249.20" shape="259.60,161.60 10.40,161.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="59.20" shape="265.20,149.60 265.20,90.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="59.20" shape="268.40,149.60 268.40,90.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="59.20" shape="274.80,170.40 274.80,229.60"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="59.20" shape="271.60,170.40 271.60,229.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="249.20" shape="280.40,155.20 529.60,155.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="249.20" shape="280.40,158.40 529.60,158.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="249.20" shape="259.60,244.80 10.40,244.80"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="249.20" shape="259.60,241.60 10.40,241.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="59.20" shape="265.20,229.60 265.20,170.40"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="59.20" shape="268.40,229.60 268.40,170.40"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="59.20" shape="274.80,250.40 274.80,309.60"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="59.20" shape="271.60,250.40 271.60,309.60"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="249.20" shape="280.40,235.20 529.60,235.20"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="249.20" shape="280.40,238.40 529.60,238.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" speed="13.89" length="249.20" shape="259.60,324.80 10.40,324.80"/>
        <lane id="B4A4_1" index="1" speed="13.89" length="249.20" shape="259.60,321.60 10.40,321.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="59.20" shape="265.20,309.60 265.20,250.40"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="59.20" shape="268.40,309.60 268.40,250.40"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="59.20" shape="274.80,330.40 274.80,389.60"/>
        <lane id="B4B5_1" index="1" speed="13.89" length="59.20" shape="271.60,330.40 271.60,389.60"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="249.20" shape="280.40,315.20 529.60,315.20"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="249.20" shape="280.40,318.40 529.60,318.40"/>
    </edge>
    <edge id="B5A5" from="B5" to="A5" priority="-1">
        <lane id="B5A5_0" index="0" speed="13.89" length="249.20" shape="259.60,404.80 10.40,404.80"/>
        <lane id="B5A5_1" index="1" speed="13.89" length="249.20" shape="259.60,401.60 10.40,401.60"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="59.20" shape="265.20,389.60 265.20,330.40"/>
        <lane id="B5B4_1" index="1" speed="13.89" length="59.20" shape="268.40,389.60 268.40,330.40"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="13.89" length="59.20" shape="274.80,410.40 274.80,469.60"/>
        <lane id="B5B6_1" index="1" speed="13.89" length="59.20" shape="271.60,410.40 271.60,469.60"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="249.20" shape="280.40,395.20 529.60,395.20"/>
        <lane id="B5C5_1" index="1" speed="13.89" length="249.20" shape="280.40,398.40 529.60,398.40"/>
    </edge>
    <edge id="B6A6" from="B6" to="A6" priority="-1">
        <lane id="B6A6_0" index="0" speed="13.89" length="249.20" shape="259.60,484.80 10.40,484.80"/>
        <lane id="B6A6_1" index="1" speed="13.89" length="249.20" shape="259.60,481.60 10.40,481.60"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="13.89" length="59.20" shape="265.20,469.60 265.20,410.40"/>
        <lane id="B6B5_1" index="1" speed="13.89" length="59.20" shape="268.40,469.60 268.40,410.40"/>
    </edge>
    <edge id="B6B7" from="B6" to="B7" priority="-1">
        <lane id="B6B7_0" index="0" speed="13.89" length="59.20" shape="274.80,490.40 274.80,549.60"/>
        <lane id="B6B7_1" index="1" speed="13.89" length="59.20" shape="271.60,490.40 271.60,549.60"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="13.89" length="249.20" shape="280.40,475.20 529.60,475.20"/>
        <lane id="B6C6_1" index="1" speed="13.89" length="249.20" shape="280.40,478.40 529.60,478.40"/>
    </edge>
    <edge id="B7A7" from="B7" to="A7" priority="-1">
        <lane id="B7A7_0" index="0" speed="13.89" length="253.20" shape="259.60,564.80 6.40,564.80"/>
        <lane id="B7A7_1" index="1" speed="13.89" length="253.20" shape="259.60,561.60 6.40,561.60"/>
    </edge>
    <edge id="B7B6" from="B7" to="B6" priority="-1">
        <lane id="B7B6_0" index="0" speed="13.89" length="59.20" shape="265.20,549.60 265.20,490.40"/>
        <lane id="B7B6_1" index="1" speed="13.89" length="59.20" shape="268.40,549.60 268.40,490.40"/>
    </edge>
    <edge id="B7C7" from="B7" to="C7" priority="-1">
        <lane id="B7C7_0" index="0" speed="13.89" length="249.20" shape="280.40,555.20 529.60,555.20"/>
        <lane id="B7C7_1" index="1" speed="13.89" length="249.20" shape="280.40,558.40 529.60,558.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="249.20" shape="529.60,4.80 280.40,4.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="249.20" shape="529.60,1.60 280.40,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="59.20" shape="544.80,10.40 544.80,69.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="59.20" shape="541.60,10.40 541.60,69.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="249.20" shape="550.40,-4.80 799.60,-4.80"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="249.20" shape="550.40,-1.60 799.60,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="249.20" shape="529.60,84.80 280.40,84.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="249.20" shape="529.60,81.60 280.40,81.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="59.20" shape="535.20,69.60 535.20,10.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="59.20" shape="538.40,69.60 538.40,10.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="59.20" shape="544.80,90.40 544.80,149.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="59.20" shape="541.60,90.40 541.60,149.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="249.20" shape="550.40,75.20 799.60,75.20"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="249.20" shape="550.40,78.40 799.60,78.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="249.20" shape="529.60,164.80 280.40,164.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="249.20" shape="529.60,161.60 280.40,161.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="59.20" shape="535.20,149.60 535.20,90.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="59.20" shape="538.40,149.60 538.40,90.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="59.20" shape="544.80,170.40 544.80,229.60"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="59.20" shape="541.60,170.40 541.60,229.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="249.20" shape="550.40,155.20 799.60,155.20"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="249.20" shape="550.40,158.40 799.60,158.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="249.20" shape="529.60,244.80 280.40,244.80"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="249.20" shape="529.60,241.60 280.40,241.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="59.20" shape="535.20,229.60 535.20,170.40"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="59.20" shape="538.40,229.60 538.40,170.40"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="59.20" shape="544.80,250.40 544.80,309.60"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="59.20" shape="541.60,250.40 541.60,309.60"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="249.20" shape="550.40,235.20 799.60,235.20"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="249.20" shape="550.40,238.40 799.60,238.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="249.20" shape="529.60,324.80 280.40,324.80"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="249.20" shape="529.60,321.60 280.40,321.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="59.20" shape="535.20,309.60 535.20,250.40"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="59.20" shape="538.40,309.60 538.40,250.40"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="59.20" shape="544.80,330.40 544.80,389.60"/>
        <lane id="C4C5_1" index="1" speed="13.89" length="59.20" shape="541.60,330.40 541.60,389.60"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="249.20" shape="550.40,315.20 799.60,315.20"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="249.20" shape="550.40,318.40 799.60,318.40"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="249.20" shape="529.60,404.80 280.40,404.80"/>
        <lane id="C5B5_1" index="1" speed="13.89" length="249.20" shape="529.60,401.60 280.40,401.60"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="59.20" shape="535.20,389.60 535.20,330.40"/>
        <lane id="C5C4_1" index="1" speed="13.89" length="59.20" shape="538.40,389.60 538.40,330.40"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" speed="13.89" length="59.20" shape="544.80,410.40 544.80,469.60"/>
        <lane id="C5C6_1" index="1" speed="13.89" length="59.20" shape="541.60,410.40 541.60,469.60"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="13.89" length="249.20" shape="550.40,395.20 799.60,395.20"/>
        <lane id="C5D5_1" index="1" speed="13.89" length="249.20" shape="550.40,398.40 799.60,398.40"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" speed="13.89" length="249.20" shape="529.60,484.80 280.40,484.80"/>
        <lane id="C6B6_1" index="1" speed="13.89" length="249.20" shape="529.60,481.60 280.40,481.60"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" speed="13.89" length="59.20" shape="535.20,469.60 535.20,410.40"/>
        <lane id="C6C5_1" index="1" speed="13.89" length="59.20" shape="538.40,469.60 538.40,410.40"/>
    </edge>
    <edge id="C6C7" from="C6" to="C7" priority="-1">
        <lane id="C6C7_0" index="0" speed="13.89" length="59.20" shape="544.80,490.40 544.80,549.60"/>
        <lane id="C6C7_1" index="1" speed="13.89" length="59.20" shape="541.60,490.40 541.60,549.60"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" speed="13.89" length="249.20" shape="550.40,475.20 799.60,475.20"/>
        <lane id="C6D6_1" index="1" speed="13.89" length="249.20" shape="550.40,478.40 799.60,478.40"/>
    </edge>
    <edge id="C7B7" from="C7" to="B7" priority="-1">
        <lane id="C7B7_0" index="0" speed="13.89" length="249.20" shape="529.60,564.80 280.40,564.80"/>
        <lane id="C7B7_1" index="1" speed="13.89" length="249.20" shape="529.60,561.60 280.40,561.60"/>
    </edge>
    <edge id="C7C6" from="C7" to="C6" priority="-1">
        <lane id="C7C6_0" index="0" speed="13.89" length="59.20" shape="535.20,549.60 535.20,490.40"/>
        <lane id="C7C6_1" index="1" speed="13.89" length="59.20" shape="538.40,549.60 538.40,490.40"/>
    </edge>
    <edge id="C7D7" from="C7" to="D7" priority="-1">
        <lane id="C7D7_0" index="0" speed="13.89" length="249.20" shape="550.40,555.20 799.60,555.20"/>
        <lane id="C7D7_1" index="1" speed="13.89" length="249.20" shape="550.40,558.40 799.60,558.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="249.20" shape="799.60,4.80 550.40,4.80"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="249.20" shape="799.60,1.60 550.40,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="59.20" shape="814.80,10.40 814.80,69.60"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="59.20" shape="811.60,10.40 811.60,69.60"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="253.20" shape="820.40,-4.80 1073.60,-4.80"/>
        <lane id="D0E0_1" index="1" speed="13.89" length="253.20" shape="820.40,-1.60 1073.60,-1.60"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="249.20" shape="799.60,84.80 550.40,84.80"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="249.20" shape="799.60,81.60 550.40,81.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="59.20" shape="805.20,69.60 805.20,10.40"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="59.20" shape="808.40,69.60 808.40,10.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="59.20" shape="814.80,90.40 814.80,149.60"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="59.20" shape="811.60,90.40 811.60,149.60"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="249.20" shape="820.40,75.20 1069.60,75.20"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="249.20" shape="820.40,78.40 1069.60,78.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="249.20" shape="799.60,164.80 550.40,164.80"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="249.20" shape="799.60,161.60 550.40,161.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="59.20" shape="805.20,149.60 805.20,90.40"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="59.20" shape="808.40,149.60 808.40,90.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="59.20" shape="814.80,170.40 814.80,229.60"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="59.20" shape="811.60,170.40 811.60,229.60"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="249.20" shape="820.40,155.20 1069.60,155.20"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="249.20" shape="820.40,158.40 1069.60,158.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="249.20" shape="799.60,244.80 550.40,244.80"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="249.20" shape="799.60,241.60 550.40,241.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="59.20" shape="805.20,229.60 805.20,170.40"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="59.20" shape="808.40,229.60 808.40,170.40"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="59.20" shape="814.80,250.40 814.80,309.60"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="59.20" shape="811.60,250.40 811.60,309.60"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="249.20" shape="820.40,235.20 1069.60,235.20"/>
        <lane id="D3E3_1" index="1" speed="13.89" length="249.20" shape="820.40,238.40 1069.60,238.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="249.20" shape="799.60,324.80 550.40,324.80"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="249.20" shape="799.60,321.60 550.40,321.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="59.20" shape="805.20,309.60 805.20,250.40"/>
        <lane id="D4D3_1" index="1" speed="13.89" length="59.20" shape="808.40,309.60 808.40,250.40"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="59.20" shape="814.80,330.40 814.80,389.60"/>
        <lane id="D4D5_1" index="1" speed="13.89" length="59.20" shape="811.60,330.40 811.60,389.60"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="249.20" shape="820.40,315.20 1069.60,315.20"/>
        <lane id="D4E4_1" index="1" speed="13.89" length="249.20" shape="820.40,318.40 1069.60,318.40"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="249.20" shape="799.60,404.80 550.40,404.80"/>
        <lane id="D5C5_1" index="1" speed="13.89" length="249.20" shape="799.60,401.60 550.40,401.60"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="13.89" length="59.20" shape="805.20,389.60 805.20,330.40"/>
        <lane id="D5D4_1" index="1" speed="13.89" length="59.20" shape="808.40,389.60 808.40,330.40"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" speed="13.89" length="59.20" shape="814.80,410.40 814.80,469.60"/>
        <lane id="D5D6_1" index="1" speed="13.89" length="59.20" shape="811.60,410.40 811.60,469.60"/>
    </edge>
    <edge id="D5E5" from="D5" to="E5" priority="-1">
        <lane id="D5E5_0" index="0" speed="13.89" length="249.20" shape="820.40,395.20 1069.60,395.20"/>
        <lane id="D5E5_1" index="1" speed="13.89" length="249.20" shape="820.40,398.40 1069.60,398.40"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" speed="13.89" length="249.20" shape="799.60,484.80 550.40,484.80"/>
        <lane id="D6C6_1" index="1" speed="13.89" length="249.20" shape="799.60,481.60 550.40,481.60"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" speed="13.89" length="59.20" shape="805.20,469.60 805.20,410.40"/>
        <lane id="D6D5_1" index="1" speed="13.89" length="59.20" shape="808.40,469.60 808.40,410.40"/>
    </edge>
    <edge id="D6D7" from="D6" to="D7" priority="-1">
        <lane id="D6D7_0" index="0" speed="13.89" length="59.20" shape="814.80,490.40 814.80,549.60"/>
        <lane id="D6D7_1" index="1" speed="13.89" length="59.20" shape="811.60,490.40 811.60,549.60"/>
    </edge>
    <edge id="D6E6" from="D6" to="E6" priority="-1">
        <lane id="D6E6_0" index="0" speed="13.89" length="249.20" shape="820.40,475.20 1069.60,475.20"/>
        <lane id="D6E6_1" index="1" speed="13.89" length="249.20" shape="820.40,478.40 1069.60,478.40"/>
    </edge>
    <edge id="D7C7" from="D7" to="C7" priority="-1">
        <lane id="D7C7_0" index="0" speed="13.89" length="249.20" shape="799.60,564.80 550.40,564.80"/>
        <lane id="D7C7_1" index="1" speed="13.89" length="249.20" shape="799.60,561.60 550.40,561.60"/>
    </edge>
    <edge id="D7D6" from="D7" to="D6" priority="-1">
        <lane id="D7D6_0" index="0" speed="13.89" length="59.20" shape="805.20,549.60 805.20,490.40"/>
        <lane id="D7D6_1" index="1" speed="13.89" length="59.20" shape="808.40,549.60 808.40,490.40"/>
    </edge>
    <edge id="D7E7" from="D7" to="E7" priority="-1">
        <lane id="D7E7_0" index="0" speed="13.89" length="253.20" shape="820.40,555.20 1073.60,555.20"/>
        <lane id="D7E7_1" index="1" speed="13.89" length="253.20" shape="820.40,558.40 1073.60,558.40"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="253.20" shape="1073.60,4.80 820.40,4.80"/>
        <lane id="E0D0_1" index="1" speed="13.89" length="253.20" shape="1073.60,1.60 820.40,1.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="63.20" shape="1084.80,6.40 1084.80,69.60"/>
        <lane id="E0E1_1" index="1" speed="13.89" length="63.20" shape="1081.60,6.40 1081.60,69.60"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="249.20" shape="1069.60,84.80 820.40,84.80"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="249.20" shape="1069.60,81.60 820.40,81.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="63.20" shape="1075.20,69.60 1075.20,6.40"/>
        <lane id="E1E0_1" index="1" speed="13.89" length="63.20" shape="1078.40,69.60 1078.40,6.40"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="59.20" shape="1084.80,90.40 1084.80,149.60"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="59.20" shape="1081.60,90.40 1081.60,149.60"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="249.20" shape="1069.60,164.80 820.40,164.80"/>
        <lane id="E2D2_1" index="1" speed="13.89" length="249.20" shape="1069.60,161.60 820.40,161.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="59.20" shape="1075.20,149.60 1075.20,90.40"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="59.20" shape="1078.40,149.60 1078.40,90.40"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="59.20" shape="1084.80,170.40 1084.80,229.60"/>
        <lane id="E2E3_1" index="1" speed="13.89" length="59.20" shape="1081.60,170.40 1081.60,229.60"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="249.20" shape="1069.60,244.80 820.40,244.80"/>
        <lane id="E3D3_1" index="1" speed="13.89" length="249.20" shape="1069.60,241.60 820.40,241.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="59.20" shape="1075.20,229.60 1075.20,170.40"/>
        <lane id="E3E2_1" index="1" speed="13.89" length="59.20" shape="1078.40,229.60 1078.40,170.40"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="59.20" shape="1084.80,250.40 1084.80,309.60"/>
        <lane id="E3E4_1" index="1" speed="13.89" length="59.20" shape="1081.60,250.40 1081.60,309.60"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="249.20" shape="1069.60,324.80 820.40,324.80"/>
        <lane id="E4D4_1" index="1" speed="13.89" length="249.20" shape="1069.60,321.60 820.40,321.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="59.20" shape="1075.20,309.60 1075.20,250.40"/>
        <lane id="E4E3_1" index="1" speed="13.89" length="59.20" shape="1078.40,309.60 1078.40,250.40"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="-1">
        <lane id="E4E5_0" index="0" speed="13.89" length="59.20" shape="1084.80,330.40 1084.80,389.60"/>
        <lane id="E4E5_1" index="1" speed="13.89" length="59.20" shape="1081.60,330.40 1081.60,389.60"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="-1">
        <lane id="E5D5_0" index="0" speed="13.89" length="249.20" shape="1069.60,404.80 820.40,404.80"/>
        <lane id="E5D5_1" index="1" speed="13.89" length="249.20" shape="1069.60,401.60 820.40,401.60"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="-1">
        <lane id="E5E4_0" index="0" speed="13.89" length="59.20" shape="1075.20,389.60 1075.20,330.40"/>
        <lane id="E5E4_1" index="1" speed="13.89" length="59.20" shape="1078.40,389.60 1078.40,330.40"/>
    </edge>
    <edge id="E5E6" from="E5" to="E6" priority="-1">
        <lane id="E5E6_0" index="0" speed="13.89" length="59.20" shape="1084.80,410.40 1084.80,469.60"/>
        <lane id="E5E6_1" index="1" speed="13.89" length="59.20" shape="1081.60,410.40 1081.60,469.60"/>
    </edge>
    <edge id="E6D6" from="E6" to="D6" priority="-1">
        <lane id="E6D6_0" index="0" speed="13.89" length="249.20" shape="1069.60,484.80 820.40,484.80"/>
        <lane id="E6D6_1" index="1" speed="13.89" length="249.20" shape="1069.60,481.60 820.40,481.60"/>
    </edge>
    <edge id="E6E5" from="E6" to="E5" priority="-1">
        <lane id="E6E5_0" index="0" speed="13.89" length="59.20" shape="1075.20,469.60 1075.20,410.40"/>
        <lane id="E6E5_1" index="1" speed="13.89" length="59.20" shape="1078.40,469.60 1078.40,410.40"/>
    </edge>
    <edge id="E6E7" from="E6" to="E7" priority="-1">
        <lane id="E6E7_0" index="0" speed="13.89" length="63.20" shape="1084.80,490.40 1084.80,553.60"/>
        <lane id="E6E7_1" index="1" speed="13.89" length="63.20" shape="1081.60,490.40 1081.60,553.60"/>
    </edge>
    <edge id="E7D7" from="E7" to="D7" priority="-1">
        <lane id="E7D7_0" index="0" speed="13.89" length="253.20" shape="1073.60,564.80 820.40,564.80"/>
        <lane id="E7D7_1" index="1" speed="13.89" length="253.20" shape="1073.60,561.60 820.40,561.60"/>
    </edge>
    <edge id="E7E6" from="E7" to="E6" priority="-1">
        <lane id="E7E6_0" index="0" speed="13.89" length="63.20" shape="1075.20,553.60 1075.20,490.40"/>
        <lane id="E7E6_1" index="1" speed="13.89" length="63.20" shape="1078.40,553.60 1078.40,490.40"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="90" state="GGGG"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrrGyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyGrrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrrGyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyGrrr"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrrGyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyGrrr"/>
    </tlLogic>
    <tlLogic id="A4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrrGyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyGrrr"/>
    </tlLogic>
    <tlLogic id="A5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrrGyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyGrrr"/>
    </tlLogic>
    <tlLogic id="A6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrrGyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyGrrr"/>
    </tlLogic>
    <tlLogic id="A7" type="static" programID="0" offset="0">
        <phase duration="90" state="GGGG"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgGGgg"/>
        <phase duration="3"  state="rrrrGyyyyyyy"/>
        <phase duration="42" state="GGGgGrrrrrrr"/>
        <phase duration="3"  state="yyyyGrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="B5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="B6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="B7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrrGyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyGrrr"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgGGgg"/>
        <phase duration="3"  state="rrrrGyyyyyyy"/>
        <phase duration="42" state="GGGgGrrrrrrr"/>
        <phase duration="3"  state="yyyyGrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="C6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="C7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrrGyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyGrrr"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrrGGGgGGgg"/>
        <phase duration="3"  state="rrrrGyyyyyyy"/>
        <phase duration="42" state="GGGgGrrrrrrr"/>
        <phase duration="3"  state="yyyyGrrrrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="D5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="D6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>
    <tlLogic id="D7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGggrrrrGGGg"/>
        <phase duration="3"  state="yyyyrrrrGyyy"/>
        <phase duration="42" state="rrrrGGGgGrrr"/>
        <phase duration="3"  state="rrrryyyyGrrr"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="90" state="GGGG"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgGGggrrrr"/>
        <phase duration="3"  state="Gyyyyyyyrrrr"/>
        <phase duration="42" state="GrrrrrrrGGGg"/>
        <phase duration="3"  state="Grrrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgGGggrrrr"/>
        <phase duration="3"  state="Gyyyyyyyrrrr"/>
        <phase duration="42" state="GrrrrrrrGGGg"/>
        <phase duration="3"  state="Grrrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgGGggrrrr"/>
        <phase duration="3"  state="Gyyyyyyyrrrr"/>
        <phase duration="42" state="GrrrrrrrGGGg"/>
        <phase duration="3"  state="Grrrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgGGggrrrr"/>
        <phase duration="3"  state="Gyyyyyyyrrrr"/>
        <phase duration="42" state="GrrrrrrrGGGg"/>
        <phase duration="3"  state="Grrrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgGGggrrrr"/>
        <phase duration="3"  state="Gyyyyyyyrrrr"/>
        <phase duration="42" state="GrrrrrrrGGGg"/>
        <phase duration="3"  state="Grrrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgGGggrrrr"/>
        <phase duration="3"  state="Gyyyyyyyrrrr"/>
        <phase duration="42" state="GrrrrrrrGGGg"/>
        <phase duration="3"  state="Grrrrrrryyyy"/>
    </tlLogic>
    <tlLogic id="E7" type="static" programID="0" offset="0">
        <phase duration="90" state="GGGG"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-6.40,6.40 6.40,6.40 6.40,-6.40 2.49,-6.04 -0.71,-4.98 -3.20,-3.20 -4.98,-0.71 -6.04,2.49">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="0.00" y="80.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_12_0 :A1_13_0 :A1_4_0 :A1_4_1 :A1_6_0 :A1_14_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_15_0" shape="-6.40,90.40 6.40,90.40 6.84,88.18 7.40,87.40 8.18,86.84 9.18,86.51 10.40,86.40 10.40,73.60 8.18,73.16 7.40,72.60 6.84,71.82 6.51,70.82 6.40,69.60 -6.40,69.60">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="A2" type="traffic_light" x="0.00" y="160.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_12_0 :A2_13_0 :A2_4_0 :A2_4_1 :A2_6_0 :A2_14_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_15_0" shape="-6.40,170.40 6.40,170.40 6.84,168.18 7.40,167.40 8.18,166.84 9.18,166.51 10.40,166.40 10.40,153.60 8.18,153.16 7.40,152.60 6.84,151.82 6.51,150.82 6.40,149.60 -6.40,149.60">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="A3" type="traffic_light" x="0.00" y="240.00" incLanes="A4A3_0 A4A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_12_0 :A3_13_0 :A3_4_0 :A3_4_1 :A3_6_0 :A3_14_0 :A3_8_0 :A3_9_0 :A3_9_1 :A3_15_0" shape="-6.40,250.40 6.40,250.40 6.84,248.18 7.40,247.40 8.18,246.84 9.18,246.51 10.40,246.40 10.40,233.60 8.18,233.16 7.40,232.60 6.84,231.82 6.51,230.82 6.40,229.60 -6.40,229.60">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="A4" type="traffic_light" x="0.00" y="320.00" incLanes="A5A4_0 A5A4_1 B4A4_0 B4A4_1 A3A4_0 A3A4_1" intLanes=":A4_0_0 :A4_0_1 :A4_12_0 :A4_13_0 :A4_4_0 :A4_4_1 :A4_6_0 :A4_14_0 :A4_8_0 :A4_9_0 :A4_9_1 :A4_15_0" shape="-6.40,330.40 6.40,330.40 6.84,328.18 7.40,327.40 8.18,326.84 9.18,326.51 10.40,326.40 10.40,313.60 8.18,313.16 7.40,312.60 6.84,311.82 6.51,310.82 6.40,309.60 -6.40,309.60">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="A5" type="traffic_light" x="0.00" y="400.00" incLanes="A6A5_0 A6A5_1 B5A5_0 B5A5_1 A4A5_0 A4A5_1" intLanes=":A5_0_0 :A5_0_1 :A5_12_0 :A5_13_0 :A5_4_0 :A5_4_1 :A5_6_0 :A5_14_0 :A5_8_0 :A5_9_0 :A5_9_1 :A5_15_0" shape="-6.40,410.40 6.40,410.40 6.84,408.18 7.40,407.40 8.18,406.84 9.18,406.51 10.40,406.40 10.40,393.60 8.18,393.16 7.40,392.60 6.84,391.82 6.51,390.82 6.40,389.60 -6.40,389.60">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="A6" type="traffic_light" x="0.00" y="480.00" incLanes="A7A6_0 A7A6_1 B6A6_0 B6A6_1 A5A6_0 A5A6_1" intLanes=":A6_0_0 :A6_0_1 :A6_12_0 :A6_13_0 :A6_4_0 :A6_4_1 :A6_6_0 :A6_14_0 :A6_8_0 :A6_9_0 :A6_9_1 :A6_15_0" shape="-6.40,490.40 6.40,490.40 6.84,488.18 7.40,487.40 8.18,486.84 9.18,486.51 10.40,486.40 10.40,473.60 8.18,473.16 7.40,472.60 6.84,471.82 6.51,470.82 6.40,469.60 -6.40,469.60">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="A7" type="traffic_light" x="0.00" y="560.00" incLanes="B7A7_0 B7A7_1 A6A7_0 A6A7_1" intLanes=":A7_0_0 :A7_0_1 :A7_2_0 :A7_2_1" shape="6.40,566.40 6.40,553.60 -6.40,553.60 -6.04,557.51 -4.98,560.71 -3.20,563.20 -0.71,564.98 2.49,566.04">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="270.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_0_1 :B0_2_0 :B0_12_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_13_0 :B0_8_0 :B0_8_1 :B0_14_0 :B0_15_0" shape="263.60,10.40 276.40,10.40 276.84,8.18 277.40,7.40 278.18,6.84 279.18,6.51 280.40,6.40 280.40,-6.40 259.60,-6.40 259.60,6.40 261.82,6.84 262.60,7.40 263.16,8.18 263.49,9.18">
        <request index="0"  response="000001100000" foes="100001100000" cont="0"/>
        <request index="1"  response="000001100000" foes="100001100000" cont="0"/>
        <request index="2"  response="011101100000" foes="011111100000" cont="0"/>
        <request index="3"  response="010000000000" foes="010000000000" cont="1"/>
        <request index="4"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="5"  response="000000000000" foes="110000000111" cont="0"/>
        <request index="6"  response="000000000000" foes="110000000111" cont="0"/>
        <request index="7"  response="001100000100" foes="001100000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="9"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="10" response="000001100000" foes="000001101100" cont="1"/>
        <request index="11" response="000001100011" foes="000001100011" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="270.00" y="80.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_20_0 :B1_21_0 :B1_5_0 :B1_6_0 :B1_6_1 :B1_22_0 :B1_23_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_24_0 :B1_25_0 :B1_15_0 :B1_16_0 :B1_16_1 :B1_26_0 :B1_27_0" shape="263.60,90.40 276.40,90.40 276.84,88.18 277.40,87.40 278.18,86.84 279.18,86.51 280.40,86.40 280.40,73.60 278.18,73.16 277.40,72.60 276.84,71.82 276.51,70.82 276.40,69.60 263.60,69.60 263.16,71.82 262.60,72.60 261.82,73.16 260.82,73.49 259.60,73.60 259.60,86.40 261.82,86.84 262.60,87.40 263.16,88.18 263.49,89.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light" x="270.00" y="160.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_20_0 :B2_21_0 :B2_5_0 :B2_6_0 :B2_6_1 :B2_22_0 :B2_23_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_24_0 :B2_25_0 :B2_15_0 :B2_16_0 :B2_16_1 :B2_26_0 :B2_27_0" shape="263.60,170.40 276.40,170.40 276.84,168.18 277.40,167.40 278.18,166.84 279.18,166.51 280.40,166.40 280.40,153.60 278.18,153.16 277.40,152.60 276.84,151.82 276.51,150.82 276.40,149.60 263.60,149.60 263.16,151.82 262.60,152.60 261.82,153.16 260.82,153.49 259.60,153.60 259.60,166.40 261.82,166.84 262.60,167.40 263.16,168.18 263.49,169.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light" x="270.00" y="240.00" incLanes="B4B3_0 B4B3_1 C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_20_0 :B3_21_0 :B3_5_0 :B3_6_0 :B3_6_1 :B3_22_0 :B3_23_0 :B3_10_0 :B3_11_0 :B3_11_1 :B3_24_0 :B3_25_0 :B3_15_0 :B3_16_0 :B3_16_1 :B3_26_0 :B3_27_0" shape="263.60,250.40 276.40,250.40 276.84,248.18 277.40,247.40 278.18,246.84 279.18,246.51 280.40,246.40 280.40,233.60 278.18,233.16 277.40,232.60 276.84,231.82 276.51,230.82 276.40,229.60 263.60,229.60 263.16,231.82 262.60,232.60 261.82,233.16 260.82,233.49 259.60,233.60 259.60,246.40 261.82,246.84 262.60,247.40 263.16,248.18 263.49,249.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B4" type="traffic_light" x="270.00" y="320.00" incLanes="B5B4_0 B5B4_1 C4B4_0 C4B4_1 B3B4_0 B3B4_1 A4B4_0 A4B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_20_0 :B4_21_0 :B4_5_0 :B4_6_0 :B4_6_1 :B4_22_0 :B4_23_0 :B4_10_0 :B4_11_0 :B4_11_1 :B4_24_0 :B4_25_0 :B4_15_0 :B4_16_0 :B4_16_1 :B4_26_0 :B4_27_0" shape="263.60,330.40 276.40,330.40 276.84,328.18 277.40,327.40 278.18,326.84 279.18,326.51 280.40,326.40 280.40,313.60 278.18,313.16 277.40,312.60 276.84,311.82 276.51,310.82 276.40,309.60 263.60,309.60 263.16,311.82 262.60,312.60 261.82,313.16 260.82,313.49 259.60,313.60 259.60,326.40 261.82,326.84 262.60,327.40 263.16,328.18 263.49,329.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B5" type="traffic_light" x="270.00" y="400.00" incLanes="B6B5_0 B6B5_1 C5B5_0 C5B5_1 B4B5_0 B4B5_1 A5B5_0 A5B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_20_0 :B5_21_0 :B5_5_0 :B5_6_0 :B5_6_1 :B5_22_0 :B5_23_0 :B5_10_0 :B5_11_0 :B5_11_1 :B5_24_0 :B5_25_0 :B5_15_0 :B5_16_0 :B5_16_1 :B5_26_0 :B5_27_0" shape="263.60,410.40 276.40,410.40 276.84,408.18 277.40,407.40 278.18,406.84 279.18,406.51 280.40,406.40 280.40,393.60 278.18,393.16 277.40,392.60 276.84,391.82 276.51,390.82 276.40,389.60 263.60,389.60 263.16,391.82 262.60,392.60 261.82,393.16 260.82,393.49 259.60,393.60 259.60,406.40 261.82,406.84 262.60,407.40 263.16,408.18 263.49,409.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B6" type="traffic_light" x="270.00" y="480.00" incLanes="B7B6_0 B7B6_1 C6B6_0 C6B6_1 B5B6_0 B5B6_1 A6B6_0 A6B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_20_0 :B6_21_0 :B6_5_0 :B6_6_0 :B6_6_1 :B6_22_0 :B6_23_0 :B6_10_0 :B6_11_0 :B6_11_1 :B6_24_0 :B6_25_0 :B6_15_0 :B6_16_0 :B6_16_1 :B6_26_0 :B6_27_0" shape="263.60,490.40 276.40,490.40 276.84,488.18 277.40,487.40 278.18,486.84 279.18,486.51 280.40,486.40 280.40,473.60 278.18,473.16 277.40,472.60 276.84,471.82 276.51,470.82 276.40,469.60 263.60,469.60 263.16,471.82 262.60,472.60 261.82,473.16 260.82,473.49 259.60,473.60 259.60,486.40 261.82,486.84 262.60,487.40 263.16,488.18 263.49,489.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="B7" type="traffic_light" x="270.00" y="560.00" incLanes="C7B7_0 C7B7_1 B6B7_0 B6B7_1 A7B7_0 A7B7_1" intLanes=":B7_0_0 :B7_0_1 :B7_12_0 :B7_13_0 :B7_4_0 :B7_4_1 :B7_6_0 :B7_14_0 :B7_8_0 :B7_9_0 :B7_9_1 :B7_15_0" shape="280.40,566.40 280.40,553.60 278.18,553.16 277.40,552.60 276.84,551.82 276.51,550.82 276.40,549.60 263.60,549.60 263.16,551.82 262.60,552.60 261.82,553.16 260.82,553.49 259.60,553.60 259.60,566.40">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="C0" type="traffic_light" x="540.00" y="0.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_12_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_13_0 :C0_8_0 :C0_8_1 :C0_14_0 :C0_15_0" shape="533.60,10.40 546.40,10.40 546.84,8.18 547.40,7.40 548.18,6.84 549.18,6.51 550.40,6.40 550.40,-6.40 529.60,-6.40 529.60,6.40 531.82,6.84 532.60,7.40 533.16,8.18 533.49,9.18">
        <request index="0"  response="000001100000" foes="100001100000" cont="0"/>
        <request index="1"  response="000001100000" foes="100001100000" cont="0"/>
        <request index="2"  response="011101100000" foes="011111100000" cont="0"/>
        <request index="3"  response="010000000000" foes="010000000000" cont="1"/>
        <request index="4"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="5"  response="000000000000" foes="110000000111" cont="0"/>
        <request index="6"  response="000000000000" foes="110000000111" cont="0"/>
        <request index="7"  response="001100000100" foes="001100000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="9"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="10" response="000001100000" foes="000001101100" cont="1"/>
        <request index="11" response="000001100011" foes="000001100011" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light" x="540.00" y="80.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_20_0 :C1_21_0 :C1_5_0 :C1_6_0 :C1_6_1 :C1_22_0 :C1_23_0 :C1_10_0 :C1_11_0 :C1_11_1 :C1_24_0 :C1_25_0 :C1_15_0 :C1_16_0 :C1_16_1 :C1_26_0 :C1_27_0" shape="533.60,90.40 546.40,90.40 546.84,88.18 547.40,87.40 548.18,86.84 549.18,86.51 550.40,86.40 550.40,73.60 548.18,73.16 547.40,72.60 546.84,71.82 546.51,70.82 546.40,69.60 533.60,69.60 533.16,71.82 532.60,72.60 531.82,73.16 530.82,73.49 529.60,73.60 529.60,86.40 531.82,86.84 532.60,87.40 533.16,88.18 533.49,89.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="540.00" y="160.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_20_0 :C2_21_0 :C2_5_0 :C2_6_0 :C2_6_1 :C2_22_0 :C2_23_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_24_0 :C2_25_0 :C2_15_0 :C2_16_0 :C2_16_1 :C2_26_0 :C2_27_0" shape="533.60,170.40 546.40,170.40 546.84,168.18 547.40,167.40 548.18,166.84 549.18,166.51 550.40,166.40 550.40,153.60 548.18,153.16 547.40,152.60 546.84,151.82 546.51,150.82 546.40,149.60 533.60,149.60 533.16,151.82 532.60,152.60 531.82,153.16 530.82,153.49 529.60,153.60 529.60,166.40 531.82,166.84 532.60,167.40 533.16,168.18 533.49,169.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="540.00" y="240.00" incLanes="C4C3_0 C4C3_1 D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_20_0 :C3_21_0 :C3_5_0 :C3_6_0 :C3_6_1 :C3_22_0 :C3_23_0 :C3_10_0 :C3_11_0 :C3_11_1 :C3_24_0 :C3_25_0 :C3_15_0 :C3_16_0 :C3_16_1 :C3_26_0 :C3_27_0" shape="533.60,250.40 546.40,250.40 546.84,248.18 547.40,247.40 548.18,246.84 549.18,246.51 550.40,246.40 550.40,233.60 548.18,233.16 547.40,232.60 546.84,231.82 546.51,230.82 546.40,229.60 533.60,229.60 533.16,231.82 532.60,232.60 531.82,233.16 530.82,233.49 529.60,233.60 529.60,246.40 531.82,246.84 532.60,247.40 533.16,248.18 533.49,249.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C4" type="traffic_light" x="540.00" y="320.00" incLanes="C5C4_0 C5C4_1 D4C4_0 D4C4_1 C3C4_0 C3C4_1 B4C4_0 B4C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_20_0 :C4_21_0 :C4_5_0 :C4_6_0 :C4_6_1 :C4_22_0 :C4_23_0 :C4_10_0 :C4_11_0 :C4_11_1 :C4_24_0 :C4_25_0 :C4_15_0 :C4_16_0 :C4_16_1 :C4_26_0 :C4_27_0" shape="533.60,330.40 546.40,330.40 546.84,328.18 547.40,327.40 548.18,326.84 549.18,326.51 550.40,326.40 550.40,313.60 548.18,313.16 547.40,312.60 546.84,311.82 546.51,310.82 546.40,309.60 533.60,309.60 533.16,311.82 532.60,312.60 531.82,313.16 530.82,313.49 529.60,313.60 529.60,326.40 531.82,326.84 532.60,327.40 533.16,328.18 533.49,329.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C5" type="traffic_light" x="540.00" y="400.00" incLanes="C6C5_0 C6C5_1 D5C5_0 D5C5_1 C4C5_0 C4C5_1 B5C5_0 B5C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_20_0 :C5_21_0 :C5_5_0 :C5_6_0 :C5_6_1 :C5_22_0 :C5_23_0 :C5_10_0 :C5_11_0 :C5_11_1 :C5_24_0 :C5_25_0 :C5_15_0 :C5_16_0 :C5_16_1 :C5_26_0 :C5_27_0" shape="533.60,410.40 546.40,410.40 546.84,408.18 547.40,407.40 548.18,406.84 549.18,406.51 550.40,406.40 550.40,393.60 548.18,393.16 547.40,392.60 546.84,391.82 546.51,390.82 546.40,389.60 533.60,389.60 533.16,391.82 532.60,392.60 531.82,393.16 530.82,393.49 529.60,393.60 529.60,406.40 531.82,406.84 532.60,407.40 533.16,408.18 533.49,409.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C6" type="traffic_light" x="540.00" y="480.00" incLanes="C7C6_0 C7C6_1 D6C6_0 D6C6_1 C5C6_0 C5C6_1 B6C6_0 B6C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_1_1 :C6_20_0 :C6_21_0 :C6_5_0 :C6_6_0 :C6_6_1 :C6_22_0 :C6_23_0 :C6_10_0 :C6_11_0 :C6_11_1 :C6_24_0 :C6_25_0 :C6_15_0 :C6_16_0 :C6_16_1 :C6_26_0 :C6_27_0" shape="533.60,490.40 546.40,490.40 546.84,488.18 547.40,487.40 548.18,486.84 549.18,486.51 550.40,486.40 550.40,473.60 548.18,473.16 547.40,472.60 546.84,471.82 546.51,470.82 546.40,469.60 533.60,469.60 533.16,471.82 532.60,472.60 531.82,473.16 530.82,473.49 529.60,473.60 529.60,486.40 531.82,486.84 532.60,487.40 533.16,488.18 533.49,489.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="C7" type="traffic_light" x="540.00" y="560.00" incLanes="D7C7_0 D7C7_1 C6C7_0 C6C7_1 B7C7_0 B7C7_1" intLanes=":C7_0_0 :C7_0_1 :C7_12_0 :C7_13_0 :C7_4_0 :C7_4_1 :C7_6_0 :C7_14_0 :C7_8_0 :C7_9_0 :C7_9_1 :C7_15_0" shape="550.40,566.40 550.40,553.60 548.18,553.16 547.40,552.60 546.84,551.82 546.51,550.82 546.40,549.60 533.60,549.60 533.16,551.82 532.60,552.60 531.82,553.16 530.82,553.49 529.60,553.60 529.60,566.40">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="D0" type="traffic_light" x="810.00" y="0.00" incLanes="D1D0_0 D1D0_1 E0D0_0 E0D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_0_1 :D0_2_0 :D0_12_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_13_0 :D0_8_0 :D0_8_1 :D0_14_0 :D0_15_0" shape="803.60,10.40 816.40,10.40 816.84,8.18 817.40,7.40 818.18,6.84 819.18,6.51 820.40,6.40 820.40,-6.40 799.60,-6.40 799.60,6.40 801.82,6.84 802.60,7.40 803.16,8.18 803.49,9.18">
        <request index="0"  response="000001100000" foes="100001100000" cont="0"/>
        <request index="1"  response="000001100000" foes="100001100000" cont="0"/>
        <request index="2"  response="011101100000" foes="011111100000" cont="0"/>
        <request index="3"  response="010000000000" foes="010000000000" cont="1"/>
        <request index="4"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="5"  response="000000000000" foes="110000000111" cont="0"/>
        <request index="6"  response="000000000000" foes="110000000111" cont="0"/>
        <request index="7"  response="001100000100" foes="001100000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="9"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="10" response="000001100000" foes="000001101100" cont="1"/>
        <request index="11" response="000001100011" foes="000001100011" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="810.00" y="80.00" incLanes="D2D1_0 D2D1_1 E1D1_0 E1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_20_0 :D1_21_0 :D1_5_0 :D1_6_0 :D1_6_1 :D1_22_0 :D1_23_0 :D1_10_0 :D1_11_0 :D1_11_1 :D1_24_0 :D1_25_0 :D1_15_0 :D1_16_0 :D1_16_1 :D1_26_0 :D1_27_0" shape="803.60,90.40 816.40,90.40 816.84,88.18 817.40,87.40 818.18,86.84 819.18,86.51 820.40,86.40 820.40,73.60 818.18,73.16 817.40,72.60 816.84,71.82 816.51,70.82 816.40,69.60 803.60,69.60 803.16,71.82 802.60,72.60 801.82,73.16 800.82,73.49 799.60,73.60 799.60,86.40 801.82,86.84 802.60,87.40 803.16,88.18 803.49,89.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D2" type="traffic_light" x="810.00" y="160.00" incLanes="D3D2_0 D3D2_1 E2D2_0 E2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_20_0 :D2_21_0 :D2_5_0 :D2_6_0 :D2_6_1 :D2_22_0 :D2_23_0 :D2_10_0 :D2_11_0 :D2_11_1 :D2_24_0 :D2_25_0 :D2_15_0 :D2_16_0 :D2_16_1 :D2_26_0 :D2_27_0" shape="803.60,170.40 816.40,170.40 816.84,168.18 817.40,167.40 818.18,166.84 819.18,166.51 820.40,166.40 820.40,153.60 818.18,153.16 817.40,152.60 816.84,151.82 816.51,150.82 816.40,149.60 803.60,149.60 803.16,151.82 802.60,152.60 801.82,153.16 800.82,153.49 799.60,153.60 799.60,166.40 801.82,166.84 802.60,167.40 803.16,168.18 803.49,169.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D3" type="traffic_light" x="810.00" y="240.00" incLanes="D4D3_0 D4D3_1 E3D3_0 E3D3_1 D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_20_0 :D3_21_0 :D3_5_0 :D3_6_0 :D3_6_1 :D3_22_0 :D3_23_0 :D3_10_0 :D3_11_0 :D3_11_1 :D3_24_0 :D3_25_0 :D3_15_0 :D3_16_0 :D3_16_1 :D3_26_0 :D3_27_0" shape="803.60,250.40 816.40,250.40 816.84,248.18 817.40,247.40 818.18,246.84 819.18,246.51 820.40,246.40 820.40,233.60 818.18,233.16 817.40,232.60 816.84,231.82 816.51,230.82 816.40,229.60 803.60,229.60 803.16,231.82 802.60,232.60 801.82,233.16 800.82,233.49 799.60,233.60 799.60,246.40 801.82,246.84 802.60,247.40 803.16,248.18 803.49,249.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D4" type="traffic_light" x="810.00" y="320.00" incLanes="D5D4_0 D5D4_1 E4D4_0 E4D4_1 D3D4_0 D3D4_1 C4D4_0 C4D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_20_0 :D4_21_0 :D4_5_0 :D4_6_0 :D4_6_1 :D4_22_0 :D4_23_0 :D4_10_0 :D4_11_0 :D4_11_1 :D4_24_0 :D4_25_0 :D4_15_0 :D4_16_0 :D4_16_1 :D4_26_0 :D4_27_0" shape="803.60,330.40 816.40,330.40 816.84,328.18 817.40,327.40 818.18,326.84 819.18,326.51 820.40,326.40 820.40,313.60 818.18,313.16 817.40,312.60 816.84,311.82 816.51,310.82 816.40,309.60 803.60,309.60 803.16,311.82 802.60,312.60 801.82,313.16 800.82,313.49 799.60,313.60 799.60,326.40 801.82,326.84 802.60,327.40 803.16,328.18 803.49,329.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D5" type="traffic_light" x="810.00" y="400.00" incLanes="D6D5_0 D6D5_1 E5D5_0 E5D5_1 D4D5_0 D4D5_1 C5D5_0 C5D5_1" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_20_0 :D5_21_0 :D5_5_0 :D5_6_0 :D5_6_1 :D5_22_0 :D5_23_0 :D5_10_0 :D5_11_0 :D5_11_1 :D5_24_0 :D5_25_0 :D5_15_0 :D5_16_0 :D5_16_1 :D5_26_0 :D5_27_0" shape="803.60,410.40 816.40,410.40 816.84,408.18 817.40,407.40 818.18,406.84 819.18,406.51 820.40,406.40 820.40,393.60 818.18,393.16 817.40,392.60 816.84,391.82 816.51,390.82 816.40,389.60 803.60,389.60 803.16,391.82 802.60,392.60 801.82,393.16 800.82,393.49 799.60,393.60 799.60,406.40 801.82,406.84 802.60,407.40 803.16,408.18 803.49,409.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D6" type="traffic_light" x="810.00" y="480.00" incLanes="D7D6_0 D7D6_1 E6D6_0 E6D6_1 D5D6_0 D5D6_1 C6D6_0 C6D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_20_0 :D6_21_0 :D6_5_0 :D6_6_0 :D6_6_1 :D6_22_0 :D6_23_0 :D6_10_0 :D6_11_0 :D6_11_1 :D6_24_0 :D6_25_0 :D6_15_0 :D6_16_0 :D6_16_1 :D6_26_0 :D6_27_0" shape="803.60,490.40 816.40,490.40 816.84,488.18 817.40,487.40 818.18,486.84 819.18,486.51 820.40,486.40 820.40,473.60 818.18,473.16 817.40,472.60 816.84,471.82 816.51,470.82 816.40,469.60 803.60,469.60 803.16,471.82 802.60,472.60 801.82,473.16 800.82,473.49 799.60,473.60 799.60,486.40 801.82,486.84 802.60,487.40 803.16,488.18 803.49,489.18">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01000000000100000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01000001100100000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01000000000100000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01000000000100000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="D7" type="traffic_light" x="810.00" y="560.00" incLanes="E7D7_0 E7D7_1 D6D7_0 D6D7_1 C7D7_0 C7D7_1" intLanes=":D7_0_0 :D7_0_1 :D7_12_0 :D7_13_0 :D7_4_0 :D7_4_1 :D7_6_0 :D7_14_0 :D7_8_0 :D7_9_0 :D7_9_1 :D7_15_0" shape="820.40,566.40 820.40,553.60 818.18,553.16 817.40,552.60 816.84,551.82 816.51,550.82 816.40,549.60 803.60,549.60 803.16,551.82 802.60,552.60 801.82,553.16 800.82,553.49 799.60,553.60 799.60,566.40">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="2"  response="011000000000" foes="011011000000" cont="1"/>
        <request index="3"  response="011000110000" foes="011000110000" cont="1"/>
        <request index="4"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="5"  response="011000000000" foes="011000001000" cont="0"/>
        <request index="6"  response="011000000111" foes="111000000111" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="1"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000001000011" foes="000001000011" cont="1"/>
    </junction>
    <junction id="E0" type="traffic_light" x="1080.00" y="0.00" incLanes="E1E0_0 E1E0_1 D0E0_0 D0E0_1" intLanes=":E0_0_0 :E0_0_1 :E0_2_0 :E0_2_1" shape="1073.60,6.40 1086.40,6.40 1086.04,2.49 1084.98,-0.71 1083.20,-3.20 1080.71,-4.98 1077.51,-6.04 1073.60,-6.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="E1" type="traffic_light" x="1080.00" y="80.00" incLanes="E2E1_0 E2E1_1 E0E1_0 E0E1_1 D1E1_0 D1E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_12_0 :E1_4_0 :E1_4_1 :E1_13_0 :E1_14_0 :E1_8_0 :E1_8_1 :E1_10_0 :E1_15_0" shape="1073.60,90.40 1086.40,90.40 1086.40,69.60 1073.60,69.60 1073.16,71.82 1072.60,72.60 1071.82,73.16 1070.82,73.49 1069.60,73.60 1069.60,86.40 1071.82,86.84 1072.60,87.40 1073.16,88.18 1073.49,89.18">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="2"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="3"  response="010000110000" foes="010000110000" cont="1"/>
        <request index="4"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="6"  response="000000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="001100000110" foes="001100000110" cont="1"/>
        <request index="8"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="9"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="10" response="000001110110" foes="000001111110" cont="0"/>
        <request index="11" response="000001000000" foes="000001000000" cont="1"/>
    </junction>
    <junction id="E2" type="traffic_light" x="1080.00" y="160.00" incLanes="E3E2_0 E3E2_1 E1E2_0 E1E2_1 D2E2_0 D2E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_12_0 :E2_4_0 :E2_4_1 :E2_13_0 :E2_14_0 :E2_8_0 :E2_8_1 :E2_10_0 :E2_15_0" shape="1073.60,170.40 1086.40,170.40 1086.40,149.60 1073.60,149.60 1073.16,151.82 1072.60,152.60 1071.82,153.16 1070.82,153.49 1069.60,153.60 1069.60,166.40 1071.82,166.84 1072.60,167.40 1073.16,168.18 1073.49,169.18">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="2"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="3"  response="010000110000" foes="010000110000" cont="1"/>
        <request index="4"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="6"  response="000000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="001100000110" foes="001100000110" cont="1"/>
        <request index="8"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="9"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="10" response="000001110110" foes="000001111110" cont="0"/>
        <request index="11" response="000001000000" foes="000001000000" cont="1"/>
    </junction>
    <junction id="E3" type="traffic_light" x="1080.00" y="240.00" incLanes="E4E3_0 E4E3_1 E2E3_0 E2E3_1 D3E3_0 D3E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_12_0 :E3_4_0 :E3_4_1 :E3_13_0 :E3_14_0 :E3_8_0 :E3_8_1 :E3_10_0 :E3_15_0" shape="1073.60,250.40 1086.40,250.40 1086.40,229.60 1073.60,229.60 1073.16,231.82 1072.60,232.60 1071.82,233.16 1070.82,233.49 1069.60,233.60 1069.60,246.40 1071.82,246.84 1072.60,247.40 1073.16,248.18 1073.49,249.18">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="2"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="3"  response="010000110000" foes="010000110000" cont="1"/>
        <request index="4"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="6"  response="000000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="001100000110" foes="001100000110" cont="1"/>
        <request index="8"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="9"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="10" response="000001110110" foes="000001111110" cont="0"/>
        <request index="11" response="000001000000" foes="000001000000" cont="1"/>
    </junction>
    <junction id="E4" type="traffic_light" x="1080.00" y="320.00" incLanes="E5E4_0 E5E4_1 E3E4_0 E3E4_1 D4E4_0 D4E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_12_0 :E4_4_0 :E4_4_1 :E4_13_0 :E4_14_0 :E4_8_0 :E4_8_1 :E4_10_0 :E4_15_0" shape="1073.60,330.40 1086.40,330.40 1086.40,309.60 1073.60,309.60 1073.16,311.82 1072.60,312.60 1071.82,313.16 1070.82,313.49 1069.60,313.60 1069.60,326.40 1071.82,326.84 1072.60,327.40 1073.16,328.18 1073.49,329.18">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="2"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="3"  response="010000110000" foes="010000110000" cont="1"/>
        <request index="4"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="6"  response="000000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="001100000110" foes="001100000110" cont="1"/>
        <request index="8"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="9"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="10" response="000001110110" foes="000001111110" cont="0"/>
        <request index="11" response="000001000000" foes="000001000000" cont="1"/>
    </junction>
    <junction id="E5" type="traffic_light" x="1080.00" y="400.00" incLanes="E6E5_0 E6E5_1 E4E5_0 E4E5_1 D5E5_0 D5E5_1" intLanes=":E5_0_0 :E5_1_0 :E5_1_1 :E5_12_0 :E5_4_0 :E5_4_1 :E5_13_0 :E5_14_0 :E5_8_0 :E5_8_1 :E5_10_0 :E5_15_0" shape="1073.60,410.40 1086.40,410.40 1086.40,389.60 1073.60,389.60 1073.16,391.82 1072.60,392.60 1071.82,393.16 1070.82,393.49 1069.60,393.60 1069.60,406.40 1071.82,406.84 1072.60,407.40 1073.16,408.18 1073.49,409.18">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="2"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="3"  response="010000110000" foes="010000110000" cont="1"/>
        <request index="4"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="6"  response="000000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="001100000110" foes="001100000110" cont="1"/>
        <request index="8"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="9"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="10" response="000001110110" foes="000001111110" cont="0"/>
        <request index="11" response="000001000000" foes="000001000000" cont="1"/>
    </junction>
    <junction id="E6" type="traffic_light" x="1080.00" y="480.00" incLanes="E7E6_0 E7E6_1 E5E6_0 E5E6_1 D6E6_0 D6E6_1" intLanes=":E6_0_0 :E6_1_0 :E6_1_1 :E6_12_0 :E6_4_0 :E6_4_1 :E6_13_0 :E6_14_0 :E6_8_0 :E6_8_1 :E6_10_0 :E6_15_0" shape="1073.60,490.40 1086.40,490.40 1086.40,469.60 1073.60,469.60 1073.16,471.82 1072.60,472.60 1071.82,473.16 1070.82,473.49 1069.60,473.60 1069.60,486.40 1071.82,486.84 1072.60,487.40 1073.16,488.18 1073.49,489.18">
        <request index="0"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="1"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="2"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="3"  response="010000110000" foes="010000110000" cont="1"/>
        <request index="4"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="5"  response="000000000000" foes="010000001000" cont="0"/>
        <request index="6"  response="000000000110" foes="110000000110" cont="1"/>
        <request index="7"  response="001100000110" foes="001100000110" cont="1"/>
        <request index="8"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="9"  response="000000000110" foes="000010000110" cont="0"/>
        <request index="10" response="000001110110" foes="000001111110" cont="0"/>
        <request index="11" response="000001000000" foes="000001000000" cont="1"/>
    </junction>
    <junction id="E7" type="traffic_light" x="1080.00" y="560.00" incLanes="E6E7_0 E6E7_1 D7E7_0 D7E7_1" intLanes=":E7_0_0 :E7_0_1 :E7_2_0 :E7_2_1" shape="1086.40,553.60 1073.60,553.60 1073.60,566.40 1077.51,566.04 1080.71,564.98 1083.20,563.20 1084.98,560.71 1086.04,557.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":A1_12_0" type="internal" x="-0.89" y="85.44" incLanes=":A1_2_0 A0A1_0 A0A1_1" intLanes=":A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1"/>
    <junction id=":A1_13_0" type="internal" x="-0.80" y="89.20" incLanes=":A1_3_0 A0A1_0 A0A1_1 B1A1_0 B1A1_1" intLanes=":A1_4_0 :A1_4_1 :A1_9_0 :A1_9_1"/>
    <junction id=":A1_14_0" type="internal" x="8.80" y="80.00" incLanes=":A1_7_0 A0A1_0 A2A1_1" intLanes=":A1_2_0 :A1_8_0"/>
    <junction id=":A1_15_0" type="internal" x="0.80" y="70.80" incLanes=":A1_11_0 A2A1_0 A2A1_1 B1A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_6_0"/>
    <junction id=":A2_12_0" type="internal" x="-0.89" y="165.44" incLanes=":A2_2_0 A1A2_0 A1A2_1" intLanes=":A2_6_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1"/>
    <junction id=":A2_13_0" type="internal" x="-0.80" y="169.20" incLanes=":A2_3_0 A1A2_0 A1A2_1 B2A2_0 B2A2_1" intLanes=":A2_4_0 :A2_4_1 :A2_9_0 :A2_9_1"/>
    <junction id=":A2_14_0" type="internal" x="8.80" y="160.00" incLanes=":A2_7_0 A1A2_0 A3A2_1" intLanes=":A2_2_0 :A2_8_0"/>
    <junction id=":A2_15_0" type="internal" x="0.80" y="150.80" incLanes=":A2_11_0 A3A2_0 A3A2_1 B2A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_6_0"/>
    <junction id=":A3_12_0" type="internal" x="-0.89" y="245.44" incLanes=":A3_2_0 A2A3_0 A2A3_1" intLanes=":A3_6_0 :A3_7_0 :A3_8_0 :A3_9_0 :A3_9_1"/>
    <junction id=":A3_13_0" type="internal" x="-0.80" y="249.20" incLanes=":A3_3_0 A2A3_0 A2A3_1 B3A3_0 B3A3_1" intLanes=":A3_4_0 :A3_4_1 :A3_9_0 :A3_9_1"/>
    <junction id=":A3_14_0" type="internal" x="8.80" y="240.00" incLanes=":A3_7_0 A2A3_0 A4A3_1" intLanes=":A3_2_0 :A3_8_0"/>
    <junction id=":A3_15_0" type="internal" x="0.80" y="230.80" incLanes=":A3_11_0 A4A3_0 A4A3_1 B3A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_6_0"/>
    <junction id=":A4_12_0" type="internal" x="-0.89" y="325.44" incLanes=":A4_2_0 A3A4_0 A3A4_1" intLanes=":A4_6_0 :A4_7_0 :A4_8_0 :A4_9_0 :A4_9_1"/>
    <junction id=":A4_13_0" type="internal" x="-0.80" y="329.20" incLanes=":A4_3_0 A3A4_0 A3A4_1 B4A4_0 B4A4_1" intLanes=":A4_4_0 :A4_4_1 :A4_9_0 :A4_9_1"/>
    <junction id=":A4_14_0" type="internal" x="8.80" y="320.00" incLanes=":A4_7_0 A3A4_0 A5A4_1" intLanes=":A4_2_0 :A4_8_0"/>
    <junction id=":A4_15_0" type="internal" x="0.80" y="310.80" incLanes=":A4_11_0 A5A4_0 A5A4_1 B4A4_1" intLanes=":A4_0_0 :A4_0_1 :A4_6_0"/>
    <junction id=":A5_12_0" type="internal" x="-0.89" y="405.44" incLanes=":A5_2_0 A4A5_0 A4A5_1" intLanes=":A5_6_0 :A5_7_0 :A5_8_0 :A5_9_0 :A5_9_1"/>
    <junction id=":A5_13_0" type="internal" x="-0.80" y="409.20" incLanes=":A5_3_0 A4A5_0 A4A5_1 B5A5_0 B5A5_1" intLanes=":A5_4_0 :A5_4_1 :A5_9_0 :A5_9_1"/>
    <junction id=":A5_14_0" type="internal" x="8.80" y="400.00" incLanes=":A5_7_0 A4A5_0 A6A5_1" intLanes=":A5_2_0 :A5_8_0"/>
    <junction id=":A5_15_0" type="internal" x="0.80" y="390.80" incLanes=":A5_11_0 A6A5_0 A6A5_1 B5A5_1" intLanes=":A5_0_0 :A5_0_1 :A5_6_0"/>
    <junction id=":A6_12_0" type="internal" x="-0.89" y="485.44" incLanes=":A6_2_0 A5A6_0 A5A6_1" intLanes=":A6_6_0 :A6_7_0 :A6_8_0 :A6_9_0 :A6_9_1"/>
    <junction id=":A6_13_0" type="internal" x="-0.80" y="489.20" incLanes=":A6_3_0 A5A6_0 A5A6_1 B6A6_0 B6A6_1" intLanes=":A6_4_0 :A6_4_1 :A6_9_0 :A6_9_1"/>
    <junction id=":A6_14_0" type="internal" x="8.80" y="480.00" incLanes=":A6_7_0 A5A6_0 A7A6_1" intLanes=":A6_2_0 :A6_8_0"/>
    <junction id=":A6_15_0" type="internal" x="0.80" y="470.80" incLanes=":A6_11_0 A7A6_0 A7A6_1 B6A6_1" intLanes=":A6_0_0 :A6_0_1 :A6_6_0"/>
    <junction id=":B0_12_0" type="internal" x="270.00" y="8.80" incLanes=":B0_3_0 A0B0_1 C0B0_0" intLanes=":B0_4_0 :B0_10_0"/>
    <junction id=":B0_13_0" type="internal" x="279.20" y="0.80" incLanes=":B0_7_0 A0B0_0 A0B0_1 B1B0_1" intLanes=":B0_2_0 :B0_8_0 :B0_8_1"/>
    <junction id=":B0_14_0" type="internal" x="264.56" y="-0.89" incLanes=":B0_10_0 C0B0_0 C0B0_1" intLanes=":B0_2_0 :B0_3_0 :B0_4_0 :B0_5_0 :B0_5_1"/>
    <junction id=":B0_15_0" type="internal" x="260.80" y="-0.80" incLanes=":B0_11_0 B1B0_0 B1B0_1 C0B0_0 C0B0_1" intLanes=":B0_0_0 :B0_0_1 :B0_5_0 :B0_5_1"/>
    <junction id=":B1_20_0" type="internal" x="269.11" y="85.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_6_0 :B1_6_1 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_11_1 :B1_16_0 :B1_16_1 :B1_18_0"/>
    <junction id=":B1_21_0" type="internal" x="269.20" y="89.20" incLanes=":B1_4_0 A1B1_1 B0B1_0 B0B1_1 C1B1_0" intLanes=":B1_5_0 :B1_11_0 :B1_11_1 :B1_18_0"/>
    <junction id=":B1_22_0" type="internal" x="275.44" y="80.89" incLanes=":B1_8_0 A1B1_0 A1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_11_0 :B1_11_1 :B1_13_0 :B1_14_0 :B1_15_0 :B1_16_0 :B1_16_1"/>
    <junction id=":B1_23_0" type="internal" x="279.20" y="80.80" incLanes=":B1_9_0 A1B1_0 A1B1_1 B0B1_0 B2B1_1" intLanes=":B1_3_0 :B1_10_0 :B1_16_0 :B1_16_1"/>
    <junction id=":B1_24_0" type="internal" x="270.89" y="74.56" incLanes=":B1_13_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_6_0 :B1_6_1 :B1_8_0 :B1_16_0 :B1_16_1 :B1_18_0 :B1_19_0"/>
    <junction id=":B1_25_0" type="internal" x="270.80" y="70.80" incLanes=":B1_14_0 A1B1_0 B2B1_0 B2B1_1 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_8_0 :B1_15_0"/>
    <junction id=":B1_26_0" type="internal" x="264.56" y="79.11" incLanes=":B1_18_0 C1B1_0 C1B1_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_6_1 :B1_11_0 :B1_11_1 :B1_13_0"/>
    <junction id=":B1_27_0" type="internal" x="260.80" y="79.20" incLanes=":B1_19_0 B0B1_1 B2B1_0 C1B1_0 C1B1_1" intLanes=":B1_0_0 :B1_6_0 :B1_6_1 :B1_13_0"/>
    <junction id=":B2_20_0" type="internal" x="269.11" y="165.44" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_6_0 :B2_6_1 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_11_1 :B2_16_0 :B2_16_1 :B2_18_0"/>
    <junction id=":B2_21_0" type="internal" x="269.20" y="169.20" incLanes=":B2_4_0 A2B2_1 B1B2_0 B1B2_1 C2B2_0" intLanes=":B2_5_0 :B2_11_0 :B2_11_1 :B2_18_0"/>
    <junction id=":B2_22_0" type="internal" x="275.44" y="160.89" incLanes=":B2_8_0 A2B2_0 A2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_11_0 :B2_11_1 :B2_13_0 :B2_14_0 :B2_15_0 :B2_16_0 :B2_16_1"/>
    <junction id=":B2_23_0" type="internal" x="279.20" y="160.80" incLanes=":B2_9_0 A2B2_0 A2B2_1 B1B2_0 B3B2_1" intLanes=":B2_3_0 :B2_10_0 :B2_16_0 :B2_16_1"/>
    <junction id=":B2_24_0" type="internal" x="270.89" y="154.56" incLanes=":B2_13_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_6_0 :B2_6_1 :B2_8_0 :B2_16_0 :B2_16_1 :B2_18_0 :B2_19_0"/>
    <junction id=":B2_25_0" type="internal" x="270.80" y="150.80" incLanes=":B2_14_0 A2B2_0 B3B2_0 B3B2_1 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_8_0 :B2_15_0"/>
    <junction id=":B2_26_0" type="internal" x="264.56" y="159.11" incLanes=":B2_18_0 C2B2_0 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1 :B2_11_0 :B2_11_1 :B2_13_0"/>
    <junction id=":B2_27_0" type="internal" x="260.80" y="159.20" incLanes=":B2_19_0 B1B2_1 B3B2_0 C2B2_0 C2B2_1" intLanes=":B2_0_0 :B2_6_0 :B2_6_1 :B2_13_0"/>
    <junction id=":B3_20_0" type="internal" x="269.11" y="245.44" incLanes=":B3_3_0 B2B3_0 B2B3_1" intLanes=":B3_6_0 :B3_6_1 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0 :B3_11_1 :B3_16_0 :B3_16_1 :B3_18_0"/>
    <junction id=":B3_21_0" type="internal" x="269.20" y="249.20" incLanes=":B3_4_0 A3B3_1 B2B3_0 B2B3_1 C3B3_0" intLanes=":B3_5_0 :B3_11_0 :B3_11_1 :B3_18_0"/>
    <junction id=":B3_22_0" type="internal" x="275.44" y="240.89" incLanes=":B3_8_0 A3B3_0 A3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_11_0 :B3_11_1 :B3_13_0 :B3_14_0 :B3_15_0 :B3_16_0 :B3_16_1"/>
    <junction id=":B3_23_0" type="internal" x="279.20" y="240.80" incLanes=":B3_9_0 A3B3_0 A3B3_1 B2B3_0 B4B3_1" intLanes=":B3_3_0 :B3_10_0 :B3_16_0 :B3_16_1"/>
    <junction id=":B3_24_0" type="internal" x="270.89" y="234.56" incLanes=":B3_13_0 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_6_0 :B3_6_1 :B3_8_0 :B3_16_0 :B3_16_1 :B3_18_0 :B3_19_0"/>
    <junction id=":B3_25_0" type="internal" x="270.80" y="230.80" incLanes=":B3_14_0 A3B3_0 B4B3_0 B4B3_1 C3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_8_0 :B3_15_0"/>
    <junction id=":B3_26_0" type="internal" x="264.56" y="239.11" incLanes=":B3_18_0 C3B3_0 C3B3_1" intLanes=":B3_1_0 :B3_1_1 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_6_1 :B3_11_0 :B3_11_1 :B3_13_0"/>
    <junction id=":B3_27_0" type="internal" x="260.80" y="239.20" incLanes=":B3_19_0 B2B3_1 B4B3_0 C3B3_0 C3B3_1" intLanes=":B3_0_0 :B3_6_0 :B3_6_1 :B3_13_0"/>
    <junction id=":B4_20_0" type="internal" x="269.11" y="325.44" incLanes=":B4_3_0 B3B4_0 B3B4_1" intLanes=":B4_6_0 :B4_6_1 :B4_8_0 :B4_9_0 :B4_10_0 :B4_11_0 :B4_11_1 :B4_16_0 :B4_16_1 :B4_18_0"/>
    <junction id=":B4_21_0" type="internal" x="269.20" y="329.20" incLanes=":B4_4_0 A4B4_1 B3B4_0 B3B4_1 C4B4_0" intLanes=":B4_5_0 :B4_11_0 :B4_11_1 :B4_18_0"/>
    <junction id=":B4_22_0" type="internal" x="275.44" y="320.89" incLanes=":B4_8_0 A4B4_0 A4B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_11_0 :B4_11_1 :B4_13_0 :B4_14_0 :B4_15_0 :B4_16_0 :B4_16_1"/>
    <junction id=":B4_23_0" type="internal" x="279.20" y="320.80" incLanes=":B4_9_0 A4B4_0 A4B4_1 B3B4_0 B5B4_1" intLanes=":B4_3_0 :B4_10_0 :B4_16_0 :B4_16_1"/>
    <junction id=":B4_24_0" type="internal" x="270.89" y="314.56" incLanes=":B4_13_0 B5B4_0 B5B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_6_0 :B4_6_1 :B4_8_0 :B4_16_0 :B4_16_1 :B4_18_0 :B4_19_0"/>
    <junction id=":B4_25_0" type="internal" x="270.80" y="310.80" incLanes=":B4_14_0 A4B4_0 B5B4_0 B5B4_1 C4B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_8_0 :B4_15_0"/>
    <junction id=":B4_26_0" type="internal" x="264.56" y="319.11" incLanes=":B4_18_0 C4B4_0 C4B4_1" intLanes=":B4_1_0 :B4_1_1 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_6_1 :B4_11_0 :B4_11_1 :B4_13_0"/>
    <junction id=":B4_27_0" type="internal" x="260.80" y="319.20" incLanes=":B4_19_0 B3B4_1 B5B4_0 C4B4_0 C4B4_1" intLanes=":B4_0_0 :B4_6_0 :B4_6_1 :B4_13_0"/>
    <junction id=":B5_20_0" type="internal" x="269.11" y="405.44" incLanes=":B5_3_0 B4B5_0 B4B5_1" intLanes=":B5_6_0 :B5_6_1 :B5_8_0 :B5_9_0 :B5_10_0 :B5_11_0 :B5_11_1 :B5_16_0 :B5_16_1 :B5_18_0"/>
    <junction id=":B5_21_0" type="internal" x="269.20" y="409.20" incLanes=":B5_4_0 A5B5_1 B4B5_0 B4B5_1 C5B5_0" intLanes=":B5_5_0 :B5_11_0 :B5_11_1 :B5_18_0"/>
    <junction id=":B5_22_0" type="internal" x="275.44" y="400.89" incLanes=":B5_8_0 A5B5_0 A5B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_3_0 :B5_11_0 :B5_11_1 :B5_13_0 :B5_14_0 :B5_15_0 :B5_16_0 :B5_16_1"/>
    <junction id=":B5_23_0" type="internal" x="279.20" y="400.80" incLanes=":B5_9_0 A5B5_0 A5B5_1 B4B5_0 B6B5_1" intLanes=":B5_3_0 :B5_10_0 :B5_16_0 :B5_16_1"/>
    <junction id=":B5_24_0" type="internal" x="270.89" y="394.56" incLanes=":B5_13_0 B6B5_0 B6B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_6_0 :B5_6_1 :B5_8_0 :B5_16_0 :B5_16_1 :B5_18_0 :B5_19_0"/>
    <junction id=":B5_25_0" type="internal" x="270.80" y="390.80" incLanes=":B5_14_0 A5B5_0 B6B5_0 B6B5_1 C5B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_8_0 :B5_15_0"/>
    <junction id=":B5_26_0" type="internal" x="264.56" y="399.11" incLanes=":B5_18_0 C5B5_0 C5B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_3_0 :B5_4_0 :B5_5_0 :B5_6_0 :B5_6_1 :B5_11_0 :B5_11_1 :B5_13_0"/>
    <junction id=":B5_27_0" type="internal" x="260.80" y="399.20" incLanes=":B5_19_0 B4B5_1 B6B5_0 C5B5_0 C5B5_1" intLanes=":B5_0_0 :B5_6_0 :B5_6_1 :B5_13_0"/>
    <junction id=":B6_20_0" type="internal" x="269.11" y="485.44" incLanes=":B6_3_0 B5B6_0 B5B6_1" intLanes=":B6_6_0 :B6_6_1 :B6_8_0 :B6_9_0 :B6_10_0 :B6_11_0 :B6_11_1 :B6_16_0 :B6_16_1 :B6_18_0"/>
    <junction id=":B6_21_0" type="internal" x="269.20" y="489.20" incLanes=":B6_4_0 A6B6_1 B5B6_0 B5B6_1 C6B6_0" intLanes=":B6_5_0 :B6_11_0 :B6_11_1 :B6_18_0"/>
    <junction id=":B6_22_0" type="internal" x="275.44" y="480.89" incLanes=":B6_8_0 A6B6_0 A6B6_1" intLanes=":B6_1_0 :B6_1_1 :B6_3_0 :B6_11_0 :B6_11_1 :B6_13_0 :B6_14_0 :B6_15_0 :B6_16_0 :B6_16_1"/>
    <junction id=":B6_23_0" type="internal" x="279.20" y="480.80" incLanes=":B6_9_0 A6B6_0 A6B6_1 B5B6_0 B7B6_1" intLanes=":B6_3_0 :B6_10_0 :B6_16_0 :B6_16_1"/>
    <junction id=":B6_24_0" type="internal" x="270.89" y="474.56" incLanes=":B6_13_0 B7B6_0 B7B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_6_0 :B6_6_1 :B6_8_0 :B6_16_0 :B6_16_1 :B6_18_0 :B6_19_0"/>
    <junction id=":B6_25_0" type="internal" x="270.80" y="470.80" incLanes=":B6_14_0 A6B6_0 B7B6_0 B7B6_1 C6B6_1" intLanes=":B6_1_0 :B6_1_1 :B6_8_0 :B6_15_0"/>
    <junction id=":B6_26_0" type="internal" x="264.56" y="479.11" incLanes=":B6_18_0 C6B6_0 C6B6_1" intLanes=":B6_1_0 :B6_1_1 :B6_3_0 :B6_4_0 :B6_5_0 :B6_6_0 :B6_6_1 :B6_11_0 :B6_11_1 :B6_13_0"/>
    <junction id=":B6_27_0" type="internal" x="260.80" y="479.20" incLanes=":B6_19_0 B5B6_1 B7B6_0 C6B6_0 C6B6_1" intLanes=":B6_0_0 :B6_6_0 :B6_6_1 :B6_13_0"/>
    <junction id=":B7_12_0" type="internal" x="275.44" y="560.89" incLanes=":B7_2_0 A7B7_0 A7B7_1" intLanes=":B7_6_0 :B7_7_0 :B7_8_0 :B7_9_0 :B7_9_1"/>
    <junction id=":B7_13_0" type="internal" x="279.20" y="560.80" incLanes=":B7_3_0 A7B7_0 A7B7_1 B6B7_0 B6B7_1" intLanes=":B7_4_0 :B7_4_1 :B7_9_0 :B7_9_1"/>
    <junction id=":B7_14_0" type="internal" x="270.00" y="551.20" incLanes=":B7_7_0 A7B7_0 C7B7_1" intLanes=":B7_2_0 :B7_8_0"/>
    <junction id=":B7_15_0" type="internal" x="260.80" y="559.20" incLanes=":B7_11_0 B6B7_1 C7B7_0 C7B7_1" intLanes=":B7_0_0 :B7_0_1 :B7_6_0"/>
    <junction id=":C0_12_0" type="internal" x="540.00" y="8.80" incLanes=":C0_3_0 B0C0_1 D0C0_0" intLanes=":C0_4_0 :C0_10_0"/>
    <junction id=":C0_13_0" type="internal" x="549.20" y="0.80" incLanes=":C0_7_0 B0C0_0 B0C0_1 C1C0_1" intLanes=":C0_2_0 :C0_8_0 :C0_8_1"/>
    <junction id=":C0_14_0" type="internal" x="534.56" y="-0.89" incLanes=":C0_10_0 D0C0_0 D0C0_1" intLanes=":C0_2_0 :C0_3_0 :C0_4_0 :C0_5_0 :C0_5_1"/>
    <junction id=":C0_15_0" type="internal" x="530.80" y="-0.80" incLanes=":C0_11_0 C1C0_0 C1C0_1 D0C0_0 D0C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_5_0 :C0_5_1"/>
    <junction id=":C1_20_0" type="internal" x="539.11" y="85.44" incLanes=":C1_3_0 C0C1_0 C0C1_1" intLanes=":C1_6_0 :C1_6_1 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_11_1 :C1_16_0 :C1_16_1 :C1_18_0"/>
    <junction id=":C1_21_0" type="internal" x="539.20" y="89.20" incLanes=":C1_4_0 B1C1_1 C0C1_0 C0C1_1 D1C1_0" intLanes=":C1_5_0 :C1_11_0 :C1_11_1 :C1_18_0"/>
    <junction id=":C1_22_0" type="internal" x="545.44" y="80.89" incLanes=":C1_8_0 B1C1_0 B1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_11_0 :C1_11_1 :C1_13_0 :C1_14_0 :C1_15_0 :C1_16_0 :C1_16_1"/>
    <junction id=":C1_23_0" type="internal" x="549.20" y="80.80" incLanes=":C1_9_0 B1C1_0 B1C1_1 C0C1_0 C2C1_1" intLanes=":C1_3_0 :C1_10_0 :C1_16_0 :C1_16_1"/>
    <junction id=":C1_24_0" type="internal" x="540.89" y="74.56" incLanes=":C1_13_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_6_0 :C1_6_1 :C1_8_0 :C1_16_0 :C1_16_1 :C1_18_0 :C1_19_0"/>
    <junction id=":C1_25_0" type="internal" x="540.80" y="70.80" incLanes=":C1_14_0 B1C1_0 C2C1_0 C2C1_1 D1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_8_0 :C1_15_0"/>
    <junction id=":C1_26_0" type="internal" x="534.56" y="79.11" incLanes=":C1_18_0 D1C1_0 D1C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_6_1 :C1_11_0 :C1_11_1 :C1_13_0"/>
    <junction id=":C1_27_0" type="internal" x="530.80" y="79.20" incLanes=":C1_19_0 C0C1_1 C2C1_0 D1C1_0 D1C1_1" intLanes=":C1_0_0 :C1_6_0 :C1_6_1 :C1_13_0"/>
    <junction id=":C2_20_0" type="internal" x="539.11" y="165.44" incLanes=":C2_3_0 C1C2_0 C1C2_1" intLanes=":C2_6_0 :C2_6_1 :C2_8_0 :C2_9_0 :C2_10_0 :C2_11_0 :C2_11_1 :C2_16_0 :C2_16_1 :C2_18_0"/>
    <junction id=":C2_21_0" type="internal" x="539.20" y="169.20" incLanes=":C2_4_0 B2C2_1 C1C2_0 C1C2_1 D2C2_0" intLanes=":C2_5_0 :C2_11_0 :C2_11_1 :C2_18_0"/>
    <junction id=":C2_22_0" type="internal" x="545.44" y="160.89" incLanes=":C2_8_0 B2C2_0 B2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_11_0 :C2_11_1 :C2_13_0 :C2_14_0 :C2_15_0 :C2_16_0 :C2_16_1"/>
    <junction id=":C2_23_0" type="internal" x="549.20" y="160.80" incLanes=":C2_9_0 B2C2_0 B2C2_1 C1C2_0 C3C2_1" intLanes=":C2_3_0 :C2_10_0 :C2_16_0 :C2_16_1"/>
    <junction id=":C2_24_0" type="internal" x="540.89" y="154.56" incLanes=":C2_13_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_6_0 :C2_6_1 :C2_8_0 :C2_16_0 :C2_16_1 :C2_18_0 :C2_19_0"/>
    <junction id=":C2_25_0" type="internal" x="540.80" y="150.80" incLanes=":C2_14_0 B2C2_0 C3C2_0 C3C2_1 D2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_8_0 :C2_15_0"/>
    <junction id=":C2_26_0" type="internal" x="534.56" y="159.11" incLanes=":C2_18_0 D2C2_0 D2C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_6_0 :C2_6_1 :C2_11_0 :C2_11_1 :C2_13_0"/>
    <junction id=":C2_27_0" type="internal" x="530.80" y="159.20" incLanes=":C2_19_0 C1C2_1 C3C2_0 D2C2_0 D2C2_1" intLanes=":C2_0_0 :C2_6_0 :C2_6_1 :C2_13_0"/>
    <junction id=":C3_20_0" type="internal" x="539.11" y="245.44" incLanes=":C3_3_0 C2C3_0 C2C3_1" intLanes=":C3_6_0 :C3_6_1 :C3_8_0 :C3_9_0 :C3_10_0 :C3_11_0 :C3_11_1 :C3_16_0 :C3_16_1 :C3_18_0"/>
    <junction id=":C3_21_0" type="internal" x="539.20" y="249.20" incLanes=":C3_4_0 B3C3_1 C2C3_0 C2C3_1 D3C3_0" intLanes=":C3_5_0 :C3_11_0 :C3_11_1 :C3_18_0"/>
    <junction id=":C3_22_0" type="internal" x="545.44" y="240.89" incLanes=":C3_8_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_11_0 :C3_11_1 :C3_13_0 :C3_14_0 :C3_15_0 :C3_16_0 :C3_16_1"/>
    <junction id=":C3_23_0" type="internal" x="549.20" y="240.80" incLanes=":C3_9_0 B3C3_0 B3C3_1 C2C3_0 C4C3_1" intLanes=":C3_3_0 :C3_10_0 :C3_16_0 :C3_16_1"/>
    <junction id=":C3_24_0" type="internal" x="540.89" y="234.56" incLanes=":C3_13_0 C4C3_0 C4C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_6_0 :C3_6_1 :C3_8_0 :C3_16_0 :C3_16_1 :C3_18_0 :C3_19_0"/>
    <junction id=":C3_25_0" type="internal" x="540.80" y="230.80" incLanes=":C3_14_0 B3C3_0 C4C3_0 C4C3_1 D3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_8_0 :C3_15_0"/>
    <junction id=":C3_26_0" type="internal" x="534.56" y="239.11" incLanes=":C3_18_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_1_1 :C3_3_0 :C3_4_0 :C3_5_0 :C3_6_0 :C3_6_1 :C3_11_0 :C3_11_1 :C3_13_0"/>
    <junction id=":C3_27_0" type="internal" x="530.80" y="239.20" incLanes=":C3_19_0 C2C3_1 C4C3_0 D3C3_0 D3C3_1" intLanes=":C3_0_0 :C3_6_0 :C3_6_1 :C3_13_0"/>
    <junction id=":C4_20_0" type="internal" x="539.11" y="325.44" incLanes=":C4_3_0 C3C4_0 C3C4_1" intLanes=":C4_6_0 :C4_6_1 :C4_8_0 :C4_9_0 :C4_10_0 :C4_11_0 :C4_11_1 :C4_16_0 :C4_16_1 :C4_18_0"/>
    <junction id=":C4_21_0" type="internal" x="539.20" y="329.20" incLanes=":C4_4_0 B4C4_1 C3C4_0 C3C4_1 D4C4_0" intLanes=":C4_5_0 :C4_11_0 :C4_11_1 :C4_18_0"/>
    <junction id=":C4_22_0" type="internal" x="545.44" y="320.89" incLanes=":C4_8_0 B4C4_0 B4C4_1" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_11_0 :C4_11_1 :C4_13_0 :C4_14_0 :C4_15_0 :C4_16_0 :C4_16_1"/>
    <junction id=":C4_23_0" type="internal" x="549.20" y="320.80" incLanes=":C4_9_0 B4C4_0 B4C4_1 C3C4_0 C5C4_1" intLanes=":C4_3_0 :C4_10_0 :C4_16_0 :C4_16_1"/>
    <junction id=":C4_24_0" type="internal" x="540.89" y="314.56" incLanes=":C4_13_0 C5C4_0 C5C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_6_0 :C4_6_1 :C4_8_0 :C4_16_0 :C4_16_1 :C4_18_0 :C4_19_0"/>
    <junction id=":C4_25_0" type="internal" x="540.80" y="310.80" incLanes=":C4_14_0 B4C4_0 C5C4_0 C5C4_1 D4C4_1" intLanes=":C4_1_0 :C4_1_1 :C4_8_0 :C4_15_0"/>
    <junction id=":C4_26_0" type="internal" x="534.56" y="319.11" incLanes=":C4_18_0 D4C4_0 D4C4_1" intLanes=":C4_1_0 :C4_1_1 :C4_3_0 :C4_4_0 :C4_5_0 :C4_6_0 :C4_6_1 :C4_11_0 :C4_11_1 :C4_13_0"/>
    <junction id=":C4_27_0" type="internal" x="530.80" y="319.20" incLanes=":C4_19_0 C3C4_1 C5C4_0 D4C4_0 D4C4_1" intLanes=":C4_0_0 :C4_6_0 :C4_6_1 :C4_13_0"/>
    <junction id=":C5_20_0" type="internal" x="539.11" y="405.44" incLanes=":C5_3_0 C4C5_0 C4C5_1" intLanes=":C5_6_0 :C5_6_1 :C5_8_0 :C5_9_0 :C5_10_0 :C5_11_0 :C5_11_1 :C5_16_0 :C5_16_1 :C5_18_0"/>
    <junction id=":C5_21_0" type="internal" x="539.20" y="409.20" incLanes=":C5_4_0 B5C5_1 C4C5_0 C4C5_1 D5C5_0" intLanes=":C5_5_0 :C5_11_0 :C5_11_1 :C5_18_0"/>
    <junction id=":C5_22_0" type="internal" x="545.44" y="400.89" incLanes=":C5_8_0 B5C5_0 B5C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_3_0 :C5_11_0 :C5_11_1 :C5_13_0 :C5_14_0 :C5_15_0 :C5_16_0 :C5_16_1"/>
    <junction id=":C5_23_0" type="internal" x="549.20" y="400.80" incLanes=":C5_9_0 B5C5_0 B5C5_1 C4C5_0 C6C5_1" intLanes=":C5_3_0 :C5_10_0 :C5_16_0 :C5_16_1"/>
    <junction id=":C5_24_0" type="internal" x="540.89" y="394.56" incLanes=":C5_13_0 C6C5_0 C6C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_6_0 :C5_6_1 :C5_8_0 :C5_16_0 :C5_16_1 :C5_18_0 :C5_19_0"/>
    <junction id=":C5_25_0" type="internal" x="540.80" y="390.80" incLanes=":C5_14_0 B5C5_0 C6C5_0 C6C5_1 D5C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_8_0 :C5_15_0"/>
    <junction id=":C5_26_0" type="internal" x="534.56" y="399.11" incLanes=":C5_18_0 D5C5_0 D5C5_1" intLanes=":C5_1_0 :C5_1_1 :C5_3_0 :C5_4_0 :C5_5_0 :C5_6_0 :C5_6_1 :C5_11_0 :C5_11_1 :C5_13_0"/>
    <junction id=":C5_27_0" type="internal" x="530.80" y="399.20" incLanes=":C5_19_0 C4C5_1 C6C5_0 D5C5_0 D5C5_1" intLanes=":C5_0_0 :C5_6_0 :C5_6_1 :C5_13_0"/>
    <junction id=":C6_20_0" type="internal" x="539.11" y="485.44" incLanes=":C6_3_0 C5C6_0 C5C6_1" intLanes=":C6_6_0 :C6_6_1 :C6_8_0 :C6_9_0 :C6_10_0 :C6_11_0 :C6_11_1 :C6_16_0 :C6_16_1 :C6_18_0"/>
    <junction id=":C6_21_0" type="internal" x="539.20" y="489.20" incLanes=":C6_4_0 B6C6_1 C5C6_0 C5C6_1 D6C6_0" intLanes=":C6_5_0 :C6_11_0 :C6_11_1 :C6_18_0"/>
    <junction id=":C6_22_0" type="internal" x="545.44" y="480.89" incLanes=":C6_8_0 B6C6_0 B6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_11_0 :C6_11_1 :C6_13_0 :C6_14_0 :C6_15_0 :C6_16_0 :C6_16_1"/>
    <junction id=":C6_23_0" type="internal" x="549.20" y="480.80" incLanes=":C6_9_0 B6C6_0 B6C6_1 C5C6_0 C7C6_1" intLanes=":C6_3_0 :C6_10_0 :C6_16_0 :C6_16_1"/>
    <junction id=":C6_24_0" type="internal" x="540.89" y="474.56" incLanes=":C6_13_0 C7C6_0 C7C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_1_1 :C6_6_0 :C6_6_1 :C6_8_0 :C6_16_0 :C6_16_1 :C6_18_0 :C6_19_0"/>
    <junction id=":C6_25_0" type="internal" x="540.80" y="470.80" incLanes=":C6_14_0 B6C6_0 C7C6_0 C7C6_1 D6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_8_0 :C6_15_0"/>
    <junction id=":C6_26_0" type="internal" x="534.56" y="479.11" incLanes=":C6_18_0 D6C6_0 D6C6_1" intLanes=":C6_1_0 :C6_1_1 :C6_3_0 :C6_4_0 :C6_5_0 :C6_6_0 :C6_6_1 :C6_11_0 :C6_11_1 :C6_13_0"/>
    <junction id=":C6_27_0" type="internal" x="530.80" y="479.20" incLanes=":C6_19_0 C5C6_1 C7C6_0 D6C6_0 D6C6_1" intLanes=":C6_0_0 :C6_6_0 :C6_6_1 :C6_13_0"/>
    <junction id=":C7_12_0" type="internal" x="545.44" y="560.89" incLanes=":C7_2_0 B7C7_0 B7C7_1" intLanes=":C7_6_0 :C7_7_0 :C7_8_0 :C7_9_0 :C7_9_1"/>
    <junction id=":C7_13_0" type="internal" x="549.20" y="560.80" incLanes=":C7_3_0 B7C7_0 B7C7_1 C6C7_0 C6C7_1" intLanes=":C7_4_0 :C7_4_1 :C7_9_0 :C7_9_1"/>
    <junction id=":C7_14_0" type="internal" x="540.00" y="551.20" incLanes=":C7_7_0 B7C7_0 D7C7_1" intLanes=":C7_2_0 :C7_8_0"/>
    <junction id=":C7_15_0" type="internal" x="530.80" y="559.20" incLanes=":C7_11_0 C6C7_1 D7C7_0 D7C7_1" intLanes=":C7_0_0 :C7_0_1 :C7_6_0"/>
    <junction id=":D0_12_0" type="internal" x="810.00" y="8.80" incLanes=":D0_3_0 C0D0_1 E0D0_0" intLanes=":D0_4_0 :D0_10_0"/>
    <junction id=":D0_13_0" type="internal" x="819.20" y="0.80" incLanes=":D0_7_0 C0D0_0 C0D0_1 D1D0_1" intLanes=":D0_2_0 :D0_8_0 :D0_8_1"/>
    <junction id=":D0_14_0" type="internal" x="804.56" y="-0.89" incLanes=":D0_10_0 E0D0_0 E0D0_1" intLanes=":D0_2_0 :D0_3_0 :D0_4_0 :D0_5_0 :D0_5_1"/>
    <junction id=":D0_15_0" type="internal" x="800.80" y="-0.80" incLanes=":D0_11_0 D1D0_0 D1D0_1 E0D0_0 E0D0_1" intLanes=":D0_0_0 :D0_0_1 :D0_5_0 :D0_5_1"/>
    <junction id=":D1_20_0" type="internal" x="809.11" y="85.44" incLanes=":D1_3_0 D0D1_0 D0D1_1" intLanes=":D1_6_0 :D1_6_1 :D1_8_0 :D1_9_0 :D1_10_0 :D1_11_0 :D1_11_1 :D1_16_0 :D1_16_1 :D1_18_0"/>
    <junction id=":D1_21_0" type="internal" x="809.20" y="89.20" incLanes=":D1_4_0 C1D1_1 D0D1_0 D0D1_1 E1D1_0" intLanes=":D1_5_0 :D1_11_0 :D1_11_1 :D1_18_0"/>
    <junction id=":D1_22_0" type="internal" x="815.44" y="80.89" incLanes=":D1_8_0 C1D1_0 C1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_11_0 :D1_11_1 :D1_13_0 :D1_14_0 :D1_15_0 :D1_16_0 :D1_16_1"/>
    <junction id=":D1_23_0" type="internal" x="819.20" y="80.80" incLanes=":D1_9_0 C1D1_0 C1D1_1 D0D1_0 D2D1_1" intLanes=":D1_3_0 :D1_10_0 :D1_16_0 :D1_16_1"/>
    <junction id=":D1_24_0" type="internal" x="810.89" y="74.56" incLanes=":D1_13_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_6_0 :D1_6_1 :D1_8_0 :D1_16_0 :D1_16_1 :D1_18_0 :D1_19_0"/>
    <junction id=":D1_25_0" type="internal" x="810.80" y="70.80" incLanes=":D1_14_0 C1D1_0 D2D1_0 D2D1_1 E1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_8_0 :D1_15_0"/>
    <junction id=":D1_26_0" type="internal" x="804.56" y="79.11" incLanes=":D1_18_0 E1D1_0 E1D1_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_6_0 :D1_6_1 :D1_11_0 :D1_11_1 :D1_13_0"/>
    <junction id=":D1_27_0" type="internal" x="800.80" y="79.20" incLanes=":D1_19_0 D0D1_1 D2D1_0 E1D1_0 E1D1_1" intLanes=":D1_0_0 :D1_6_0 :D1_6_1 :D1_13_0"/>
    <junction id=":D2_20_0" type="internal" x="809.11" y="165.44" incLanes=":D2_3_0 D1D2_0 D1D2_1" intLanes=":D2_6_0 :D2_6_1 :D2_8_0 :D2_9_0 :D2_10_0 :D2_11_0 :D2_11_1 :D2_16_0 :D2_16_1 :D2_18_0"/>
    <junction id=":D2_21_0" type="internal" x="809.20" y="169.20" incLanes=":D2_4_0 C2D2_1 D1D2_0 D1D2_1 E2D2_0" intLanes=":D2_5_0 :D2_11_0 :D2_11_1 :D2_18_0"/>
    <junction id=":D2_22_0" type="internal" x="815.44" y="160.89" incLanes=":D2_8_0 C2D2_0 C2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_11_0 :D2_11_1 :D2_13_0 :D2_14_0 :D2_15_0 :D2_16_0 :D2_16_1"/>
    <junction id=":D2_23_0" type="internal" x="819.20" y="160.80" incLanes=":D2_9_0 C2D2_0 C2D2_1 D1D2_0 D3D2_1" intLanes=":D2_3_0 :D2_10_0 :D2_16_0 :D2_16_1"/>
    <junction id=":D2_24_0" type="internal" x="810.89" y="154.56" incLanes=":D2_13_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_6_0 :D2_6_1 :D2_8_0 :D2_16_0 :D2_16_1 :D2_18_0 :D2_19_0"/>
    <junction id=":D2_25_0" type="internal" x="810.80" y="150.80" incLanes=":D2_14_0 C2D2_0 D3D2_0 D3D2_1 E2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_8_0 :D2_15_0"/>
    <junction id=":D2_26_0" type="internal" x="804.56" y="159.11" incLanes=":D2_18_0 E2D2_0 E2D2_1" intLanes=":D2_1_0 :D2_1_1 :D2_3_0 :D2_4_0 :D2_5_0 :D2_6_0 :D2_6_1 :D2_11_0 :D2_11_1 :D2_13_0"/>
    <junction id=":D2_27_0" type="internal" x="800.80" y="159.20" incLanes=":D2_19_0 D1D2_1 D3D2_0 E2D2_0 E2D2_1" intLanes=":D2_0_0 :D2_6_0 :D2_6_1 :D2_13_0"/>
    <junction id=":D3_20_0" type="internal" x="809.11" y="245.44" incLanes=":D3_3_0 D2D3_0 D2D3_1" intLanes=":D3_6_0 :D3_6_1 :D3_8_0 :D3_9_0 :D3_10_0 :D3_11_0 :D3_11_1 :D3_16_0 :D3_16_1 :D3_18_0"/>
    <junction id=":D3_21_0" type="internal" x="809.20" y="249.20" incLanes=":D3_4_0 C3D3_1 D2D3_0 D2D3_1 E3D3_0" intLanes=":D3_5_0 :D3_11_0 :D3_11_1 :D3_18_0"/>
    <junction id=":D3_22_0" type="internal" x="815.44" y="240.89" incLanes=":D3_8_0 C3D3_0 C3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_11_0 :D3_11_1 :D3_13_0 :D3_14_0 :D3_15_0 :D3_16_0 :D3_16_1"/>
    <junction id=":D3_23_0" type="internal" x="819.20" y="240.80" incLanes=":D3_9_0 C3D3_0 C3D3_1 D2D3_0 D4D3_1" intLanes=":D3_3_0 :D3_10_0 :D3_16_0 :D3_16_1"/>
    <junction id=":D3_24_0" type="internal" x="810.89" y="234.56" incLanes=":D3_13_0 D4D3_0 D4D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_6_0 :D3_6_1 :D3_8_0 :D3_16_0 :D3_16_1 :D3_18_0 :D3_19_0"/>
    <junction id=":D3_25_0" type="internal" x="810.80" y="230.80" incLanes=":D3_14_0 C3D3_0 D4D3_0 D4D3_1 E3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_8_0 :D3_15_0"/>
    <junction id=":D3_26_0" type="internal" x="804.56" y="239.11" incLanes=":D3_18_0 E3D3_0 E3D3_1" intLanes=":D3_1_0 :D3_1_1 :D3_3_0 :D3_4_0 :D3_5_0 :D3_6_0 :D3_6_1 :D3_11_0 :D3_11_1 :D3_13_0"/>
    <junction id=":D3_27_0" type="internal" x="800.80" y="239.20" incLanes=":D3_19_0 D2D3_1 D4D3_0 E3D3_0 E3D3_1" intLanes=":D3_0_0 :D3_6_0 :D3_6_1 :D3_13_0"/>
    <junction id=":D4_20_0" type="internal" x="809.11" y="325.44" incLanes=":D4_3_0 D3D4_0 D3D4_1" intLanes=":D4_6_0 :D4_6_1 :D4_8_0 :D4_9_0 :D4_10_0 :D4_11_0 :D4_11_1 :D4_16_0 :D4_16_1 :D4_18_0"/>
    <junction id=":D4_21_0" type="internal" x="809.20" y="329.20" incLanes=":D4_4_0 C4D4_1 D3D4_0 D3D4_1 E4D4_0" intLanes=":D4_5_0 :D4_11_0 :D4_11_1 :D4_18_0"/>
    <junction id=":D4_22_0" type="internal" x="815.44" y="320.89" incLanes=":D4_8_0 C4D4_0 C4D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_11_0 :D4_11_1 :D4_13_0 :D4_14_0 :D4_15_0 :D4_16_0 :D4_16_1"/>
    <junction id=":D4_23_0" type="internal" x="819.20" y="320.80" incLanes=":D4_9_0 C4D4_0 C4D4_1 D3D4_0 D5D4_1" intLanes=":D4_3_0 :D4_10_0 :D4_16_0 :D4_16_1"/>
    <junction id=":D4_24_0" type="internal" x="810.89" y="314.56" incLanes=":D4_13_0 D5D4_0 D5D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_6_0 :D4_6_1 :D4_8_0 :D4_16_0 :D4_16_1 :D4_18_0 :D4_19_0"/>
    <junction id=":D4_25_0" type="internal" x="810.80" y="310.80" incLanes=":D4_14_0 C4D4_0 D5D4_0 D5D4_1 E4D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_8_0 :D4_15_0"/>
    <junction id=":D4_26_0" type="internal" x="804.56" y="319.11" incLanes=":D4_18_0 E4D4_0 E4D4_1" intLanes=":D4_1_0 :D4_1_1 :D4_3_0 :D4_4_0 :D4_5_0 :D4_6_0 :D4_6_1 :D4_11_0 :D4_11_1 :D4_13_0"/>
    <junction id=":D4_27_0" type="internal" x="800.80" y="319.20" incLanes=":D4_19_0 D3D4_1 D5D4_0 E4D4_0 E4D4_1" intLanes=":D4_0_0 :D4_6_0 :D4_6_1 :D4_13_0"/>
    <junction id=":D5_20_0" type="internal" x="809.11" y="405.44" incLanes=":D5_3_0 D4D5_0 D4D5_1" intLanes=":D5_6_0 :D5_6_1 :D5_8_0 :D5_9_0 :D5_10_0 :D5_11_0 :D5_11_1 :D5_16_0 :D5_16_1 :D5_18_0"/>
    <junction id=":D5_21_0" type="internal" x="809.20" y="409.20" incLanes=":D5_4_0 C5D5_1 D4D5_0 D4D5_1 E5D5_0" intLanes=":D5_5_0 :D5_11_0 :D5_11_1 :D5_18_0"/>
    <junction id=":D5_22_0" type="internal" x="815.44" y="400.89" incLanes=":D5_8_0 C5D5_0 C5D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_3_0 :D5_11_0 :D5_11_1 :D5_13_0 :D5_14_0 :D5_15_0 :D5_16_0 :D5_16_1"/>
    <junction id=":D5_23_0" type="internal" x="819.20" y="400.80" incLanes=":D5_9_0 C5D5_0 C5D5_1 D4D5_0 D6D5_1" intLanes=":D5_3_0 :D5_10_0 :D5_16_0 :D5_16_1"/>
    <junction id=":D5_24_0" type="internal" x="810.89" y="394.56" incLanes=":D5_13_0 D6D5_0 D6D5_1" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_6_0 :D5_6_1 :D5_8_0 :D5_16_0 :D5_16_1 :D5_18_0 :D5_19_0"/>
    <junction id=":D5_25_0" type="internal" x="810.80" y="390.80" incLanes=":D5_14_0 C5D5_0 D6D5_0 D6D5_1 E5D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_8_0 :D5_15_0"/>
    <junction id=":D5_26_0" type="internal" x="804.56" y="399.11" incLanes=":D5_18_0 E5D5_0 E5D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_3_0 :D5_4_0 :D5_5_0 :D5_6_0 :D5_6_1 :D5_11_0 :D5_11_1 :D5_13_0"/>
    <junction id=":D5_27_0" type="internal" x="800.80" y="399.20" incLanes=":D5_19_0 D4D5_1 D6D5_0 E5D5_0 E5D5_1" intLanes=":D5_0_0 :D5_6_0 :D5_6_1 :D5_13_0"/>
    <junction id=":D6_20_0" type="internal" x="809.11" y="485.44" incLanes=":D6_3_0 D5D6_0 D5D6_1" intLanes=":D6_6_0 :D6_6_1 :D6_8_0 :D6_9_0 :D6_10_0 :D6_11_0 :D6_11_1 :D6_16_0 :D6_16_1 :D6_18_0"/>
    <junction id=":D6_21_0" type="internal" x="809.20" y="489.20" incLanes=":D6_4_0 C6D6_1 D5D6_0 D5D6_1 E6D6_0" intLanes=":D6_5_0 :D6_11_0 :D6_11_1 :D6_18_0"/>
    <junction id=":D6_22_0" type="internal" x="815.44" y="480.89" incLanes=":D6_8_0 C6D6_0 C6D6_1" intLanes=":D6_1_0 :D6_1_1 :D6_3_0 :D6_11_0 :D6_11_1 :D6_13_0 :D6_14_0 :D6_15_0 :D6_16_0 :D6_16_1"/>
    <junction id=":D6_23_0" type="internal" x="819.20" y="480.80" incLanes=":D6_9_0 C6D6_0 C6D6_1 D5D6_0 D7D6_1" intLanes=":D6_3_0 :D6_10_0 :D6_16_0 :D6_16_1"/>
    <junction id=":D6_24_0" type="internal" x="810.89" y="474.56" incLanes=":D6_13_0 D7D6_0 D7D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_6_0 :D6_6_1 :D6_8_0 :D6_16_0 :D6_16_1 :D6_18_0 :D6_19_0"/>
    <junction id=":D6_25_0" type="internal" x="810.80" y="470.80" incLanes=":D6_14_0 C6D6_0 D7D6_0 D7D6_1 E6D6_1" intLanes=":D6_1_0 :D6_1_1 :D6_8_0 :D6_15_0"/>
    <junction id=":D6_26_0" type="internal" x="804.56" y="479.11" incLanes=":D6_18_0 E6D6_0 E6D6_1" intLanes=":D6_1_0 :D6_1_1 :D6_3_0 :D6_4_0 :D6_5_0 :D6_6_0 :D6_6_1 :D6_11_0 :D6_11_1 :D6_13_0"/>
    <junction id=":D6_27_0" type="internal" x="800.80" y="479.20" incLanes=":D6_19_0 D5D6_1 D7D6_0 E6D6_0 E6D6_1" intLanes=":D6_0_0 :D6_6_0 :D6_6_1 :D6_13_0"/>
    <junction id=":D7_12_0" type="internal" x="815.44" y="560.89" incLanes=":D7_2_0 C7D7_0 C7D7_1" intLanes=":D7_6_0 :D7_7_0 :D7_8_0 :D7_9_0 :D7_9_1"/>
    <junction id=":D7_13_0" type="internal" x="819.20" y="560.80" incLanes=":D7_3_0 C7D7_0 C7D7_1 D6D7_0 D6D7_1" intLanes=":D7_4_0 :D7_4_1 :D7_9_0 :D7_9_1"/>
    <junction id=":D7_14_0" type="internal" x="810.00" y="551.20" incLanes=":D7_7_0 C7D7_0 E7D7_1" intLanes=":D7_2_0 :D7_8_0"/>
    <junction id=":D7_15_0" type="internal" x="800.80" y="559.20" incLanes=":D7_11_0 D6D7_1 E7D7_0 E7D7_1" intLanes=":D7_0_0 :D7_0_1 :D7_6_0"/>
    <junction id=":E1_12_0" type="internal" x="1079.20" y="89.20" incLanes=":E1_3_0 D1E1_1 E0E1_0 E0E1_1" intLanes=":E1_4_0 :E1_4_1 :E1_10_0"/>
    <junction id=":E1_13_0" type="internal" x="1080.89" y="74.56" incLanes=":E1_6_0 E2E1_0 E2E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_10_0 :E1_11_0"/>
    <junction id=":E1_14_0" type="internal" x="1080.80" y="70.80" incLanes=":E1_7_0 D1E1_0 D1E1_1 E2E1_0 E2E1_1" intLanes=":E1_1_0 :E1_1_1 :E1_8_0 :E1_8_1"/>
    <junction id=":E1_15_0" type="internal" x="1071.20" y="80.00" incLanes=":E1_11_0 E0E1_1 E2E1_0" intLanes=":E1_0_0 :E1_6_0"/>
    <junction id=":E2_12_0" type="internal" x="1079.20" y="169.20" incLanes=":E2_3_0 D2E2_1 E1E2_0 E1E2_1" intLanes=":E2_4_0 :E2_4_1 :E2_10_0"/>
    <junction id=":E2_13_0" type="internal" x="1080.89" y="154.56" incLanes=":E2_6_0 E3E2_0 E3E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_10_0 :E2_11_0"/>
    <junction id=":E2_14_0" type="internal" x="1080.80" y="150.80" incLanes=":E2_7_0 D2E2_0 D2E2_1 E3E2_0 E3E2_1" intLanes=":E2_1_0 :E2_1_1 :E2_8_0 :E2_8_1"/>
    <junction id=":E2_15_0" type="internal" x="1071.20" y="160.00" incLanes=":E2_11_0 E1E2_1 E3E2_0" intLanes=":E2_0_0 :E2_6_0"/>
    <junction id=":E3_12_0" type="internal" x="1079.20" y="249.20" incLanes=":E3_3_0 D3E3_1 E2E3_0 E2E3_1" intLanes=":E3_4_0 :E3_4_1 :E3_10_0"/>
    <junction id=":E3_13_0" type="internal" x="1080.89" y="234.56" incLanes=":E3_6_0 E4E3_0 E4E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_10_0 :E3_11_0"/>
    <junction id=":E3_14_0" type="internal" x="1080.80" y="230.80" incLanes=":E3_7_0 D3E3_0 D3E3_1 E4E3_0 E4E3_1" intLanes=":E3_1_0 :E3_1_1 :E3_8_0 :E3_8_1"/>
    <junction id=":E3_15_0" type="internal" x="1071.20" y="240.00" incLanes=":E3_11_0 E2E3_1 E4E3_0" intLanes=":E3_0_0 :E3_6_0"/>
    <junction id=":E4_12_0" type="internal" x="1079.20" y="329.20" incLanes=":E4_3_0 D4E4_1 E3E4_0 E3E4_1" intLanes=":E4_4_0 :E4_4_1 :E4_10_0"/>
    <junction id=":E4_13_0" type="internal" x="1080.89" y="314.56" incLanes=":E4_6_0 E5E4_0 E5E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_10_0 :E4_11_0"/>
    <junction id=":E4_14_0" type="internal" x="1080.80" y="310.80" incLanes=":E4_7_0 D4E4_0 D4E4_1 E5E4_0 E5E4_1" intLanes=":E4_1_0 :E4_1_1 :E4_8_0 :E4_8_1"/>
    <junction id=":E4_15_0" type="internal" x="1071.20" y="320.00" incLanes=":E4_11_0 E3E4_1 E5E4_0" intLanes=":E4_0_0 :E4_6_0"/>
    <junction id=":E5_12_0" type="internal" x="1079.20" y="409.20" incLanes=":E5_3_0 D5E5_1 E4E5_0 E4E5_1" intLanes=":E5_4_0 :E5_4_1 :E5_10_0"/>
    <junction id=":E5_13_0" type="internal" x="1080.89" y="394.56" incLanes=":E5_6_0 E6E5_0 E6E5_1" intLanes=":E5_0_0 :E5_1_0 :E5_1_1 :E5_10_0 :E5_11_0"/>
    <junction id=":E5_14_0" type="internal" x="1080.80" y="390.80" incLanes=":E5_7_0 D5E5_0 D5E5_1 E6E5_0 E6E5_1" intLanes=":E5_1_0 :E5_1_1 :E5_8_0 :E5_8_1"/>
    <junction id=":E5_15_0" type="internal" x="1071.20" y="400.00" incLanes=":E5_11_0 E4E5_1 E6E5_0" intLanes=":E5_0_0 :E5_6_0"/>
    <junction id=":E6_12_0" type="internal" x="1079.20" y="489.20" incLanes=":E6_3_0 D6E6_1 E5E6_0 E5E6_1" intLanes=":E6_4_0 :E6_4_1 :E6_10_0"/>
    <junction id=":E6_13_0" type="internal" x="1080.89" y="474.56" incLanes=":E6_6_0 E7E6_0 E7E6_1" intLanes=":E6_0_0 :E6_1_0 :E6_1_1 :E6_10_0 :E6_11_0"/>
    <junction id=":E6_14_0" type="internal" x="1080.80" y="470.80" incLanes=":E6_7_0 D6E6_0 D6E6_1 E7E6_0 E7E6_1" intLanes=":E6_1_0 :E6_1_1 :E6_8_0 :E6_8_1"/>
    <junction id=":E6_15_0" type="internal" x="1071.20" y="480.00" incLanes=":E6_11_0 E5E6_1 E7E6_0" intLanes=":E6_0_0 :E6_6_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="A0A1" to="A1A0" fromLane="1" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="t" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_8_0" tl="B0" linkIndex="8" dir="s" state="O"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_8_1" tl="B0" linkIndex="9" dir="s" state="O"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_10_0" tl="B0" linkIndex="10" dir="l" state="o"/>
    <connection from="A0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_11_0" tl="B0" linkIndex="11" dir="t" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="l" state="O"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" tl="A0" linkIndex="1" dir="l" state="O"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_8_0" tl="A2" linkIndex="8" dir="r" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_9_0" tl="A2" linkIndex="9" dir="s" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_9_1" tl="A2" linkIndex="10" dir="s" state="O"/>
    <connection from="A1A2" to="A2A1" fromLane="1" toLane="1" via=":A2_11_0" tl="A2" linkIndex="11" dir="t" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_15_0" tl="B1" linkIndex="15" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_16_0" tl="B1" linkIndex="16" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_16_1" tl="B1" linkIndex="17" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_18_0" tl="B1" linkIndex="18" dir="l" state="o"/>
    <connection from="A1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_19_0" tl="B1" linkIndex="19" dir="t" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="s" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="A2A1" to="A1A2" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="t" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_8_0" tl="A3" linkIndex="8" dir="r" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_9_0" tl="A3" linkIndex="9" dir="s" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_9_1" tl="A3" linkIndex="10" dir="s" state="O"/>
    <connection from="A2A3" to="A3A2" fromLane="1" toLane="1" via=":A3_11_0" tl="A3" linkIndex="11" dir="t" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_15_0" tl="B2" linkIndex="15" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_16_0" tl="B2" linkIndex="16" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_16_1" tl="B2" linkIndex="17" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_18_0" tl="B2" linkIndex="18" dir="l" state="o"/>
    <connection from="A2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_19_0" tl="B2" linkIndex="19" dir="t" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="s" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A3A2" to="A2A3" fromLane="1" toLane="1" via=":A2_3_0" tl="A2" linkIndex="3" dir="t" state="o"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_8_0" tl="A4" linkIndex="8" dir="r" state="O"/>
    <connection from="A3A4" to="A4A5" fromLane="0" toLane="0" via=":A4_9_0" tl="A4" linkIndex="9" dir="s" state="O"/>
    <connection from="A3A4" to="A4A5" fromLane="1" toLane="1" via=":A4_9_1" tl="A4" linkIndex="10" dir="s" state="O"/>
    <connection from="A3A4" to="A4A3" fromLane="1" toLane="1" via=":A4_11_0" tl="A4" linkIndex="11" dir="t" state="o"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_15_0" tl="B3" linkIndex="15" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_16_0" tl="B3" linkIndex="16" dir="s" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_16_1" tl="B3" linkIndex="17" dir="s" state="o"/>
    <connection from="A3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_18_0" tl="B3" linkIndex="18" dir="l" state="o"/>
    <connection from="A3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_19_0" tl="B3" linkIndex="19" dir="t" state="o"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="s" state="O"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_1" tl="A3" linkIndex="1" dir="s" state="O"/>
    <connection from="A4A3" to="A3B3" fromLane="1" toLane="1" via=":A3_2_0" tl="A3" linkIndex="2" dir="l" state="o"/>
    <connection from="A4A3" to="A3A4" fromLane="1" toLane="1" via=":A3_3_0" tl="A3" linkIndex="3" dir="t" state="o"/>
    <connection from="A4A5" to="A5B5" fromLane="0" toLane="0" via=":A5_8_0" tl="A5" linkIndex="8" dir="r" state="O"/>
    <connection from="A4A5" to="A5A6" fromLane="0" toLane="0" via=":A5_9_0" tl="A5" linkIndex="9" dir="s" state="O"/>
    <connection from="A4A5" to="A5A6" fromLane="1" toLane="1" via=":A5_9_1" tl="A5" linkIndex="10" dir="s" state="O"/>
    <connection from="A4A5" to="A5A4" fromLane="1" toLane="1" via=":A5_11_0" tl="A5" linkIndex="11" dir="t" state="o"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_15_0" tl="B4" linkIndex="15" dir="r" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_16_0" tl="B4" linkIndex="16" dir="s" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_16_1" tl="B4" linkIndex="17" dir="s" state="o"/>
    <connection from="A4B4" to="B4B5" fromLane="1" toLane="1" via=":B4_18_0" tl="B4" linkIndex="18" dir="l" state="o"/>
    <connection from="A4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_19_0" tl="B4" linkIndex="19" dir="t" state="o"/>
    <connection from="A5A4" to="A4A3" fromLane="0" toLane="0" via=":A4_0_0" tl="A4" linkIndex="0" dir="s" state="O"/>
    <connection from="A5A4" to="A4A3" fromLane="1" toLane="1" via=":A4_0_1" tl="A4" linkIndex="1" dir="s" state="O"/>
    <connection from="A5A4" to="A4B4" fromLane="1" toLane="1" via=":A4_2_0" tl="A4" linkIndex="2" dir="l" state="o"/>
    <connection from="A5A4" to="A4A5" fromLane="1" toLane="1" via=":A4_3_0" tl="A4" linkIndex="3" dir="t" state="o"/>
    <connection from="A5A6" to="A6B6" fromLane="0" toLane="0" via=":A6_8_0" tl="A6" linkIndex="8" dir="r" state="O"/>
    <connection from="A5A6" to="A6A7" fromLane="0" toLane="0" via=":A6_9_0" tl="A6" linkIndex="9" dir="s" state="O"/>
    <connection from="A5A6" to="A6A7" fromLane="1" toLane="1" via=":A6_9_1" tl="A6" linkIndex="10" dir="s" state="O"/>
    <connection from="A5A6" to="A6A5" fromLane="1" toLane="1" via=":A6_11_0" tl="A6" linkIndex="11" dir="t" state="o"/>
    <connection from="A5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_15_0" tl="B5" linkIndex="15" dir="r" state="o"/>
    <connection from="A5B5" to="B5C5" fromLane="0" toLane="0" via=":B5_16_0" tl="B5" linkIndex="16" dir="s" state="o"/>
    <connection from="A5B5" to="B5C5" fromLane="1" toLane="1" via=":B5_16_1" tl="B5" linkIndex="17" dir="s" state="o"/>
    <connection from="A5B5" to="B5B6" fromLane="1" toLane="1" via=":B5_18_0" tl="B5" linkIndex="18" dir="l" state="o"/>
    <connection from="A5B5" to="B5A5" fromLane="1" toLane="1" via=":B5_19_0" tl="B5" linkIndex="19" dir="t" state="o"/>
    <connection from="A6A5" to="A5A4" fromLane="0" toLane="0" via=":A5_0_0" tl="A5" linkIndex="0" dir="s" state="O"/>
    <connection from="A6A5" to="A5A4" fromLane="1" toLane="1" via=":A5_0_1" tl="A5" linkIndex="1" dir="s" state="O"/>
    <connection from="A6A5" to="A5B5" fromLane="1" toLane="1" via=":A5_2_0" tl="A5" linkIndex="2" dir="l" state="o"/>
    <connection from="A6A5" to="A5A6" fromLane="1" toLane="1" via=":A5_3_0" tl="A5" linkIndex="3" dir="t" state="o"/>
    <connection from="A6A7" to="A7B7" fromLane="0" toLane="0" via=":A7_2_0" tl="A7" linkIndex="2" dir="r" state="O"/>
    <connection from="A6A7" to="A7B7" fromLane="1" toLane="1" via=":A7_2_1" tl="A7" linkIndex="3" dir="r" state="O"/>
    <connection from="A6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_15_0" tl="B6" linkIndex="15" dir="r" state="o"/>
    <connection from="A6B6" to="B6C6" fromLane="0" toLane="0" via=":B6_16_0" tl="B6" linkIndex="16" dir="s" state="o"/>
    <connection from="A6B6" to="B6C6" fromLane="1" toLane="1" via=":B6_16_1" tl="B6" linkIndex="17" dir="s" state="o"/>
    <connection from="A6B6" to="B6B7" fromLane="1" toLane="1" via=":B6_18_0" tl="B6" linkIndex="18" dir="l" state="o"/>
    <connection from="A6B6" to="B6A6" fromLane="1" toLane="1" via=":B6_19_0" tl="B6" linkIndex="19" dir="t" state="o"/>
    <connection from="A7A6" to="A6A5" fromLane="0" toLane="0" via=":A6_0_0" tl="A6" linkIndex="0" dir="s" state="O"/>
    <connection from="A7A6" to="A6A5" fromLane="1" toLane="1" via=":A6_0_1" tl="A6" linkIndex="1" dir="s" state="O"/>
    <connection from="A7A6" to="A6B6" fromLane="1" toLane="1" via=":A6_2_0" tl="A6" linkIndex="2" dir="l" state="o"/>
    <connection from="A7A6" to="A6A7" fromLane="1" toLane="1" via=":A6_3_0" tl="A6" linkIndex="3" dir="t" state="o"/>
    <connection from="A7B7" to="B7B6" fromLane="0" toLane="0" via=":B7_8_0" tl="B7" linkIndex="8" dir="r" state="O"/>
    <connection from="A7B7" to="B7C7" fromLane="0" toLane="0" via=":B7_9_0" tl="B7" linkIndex="9" dir="s" state="O"/>
    <connection from="A7B7" to="B7C7" fromLane="1" toLane="1" via=":B7_9_1" tl="B7" linkIndex="10" dir="s" state="O"/>
    <connection from="A7B7" to="B7A7" fromLane="1" toLane="1" via=":B7_11_0" tl="B7" linkIndex="11" dir="t" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" tl="A0" linkIndex="2" dir="r" state="O"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" tl="A0" linkIndex="3" dir="r" state="O"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_10_0" tl="B1" linkIndex="10" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_11_0" tl="B1" linkIndex="11" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_11_1" tl="B1" linkIndex="12" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_13_0" tl="B1" linkIndex="13" dir="l" state="o"/>
    <connection from="B0B1" to="B1B0" fromLane="1" toLane="1" via=":B1_14_0" tl="B1" linkIndex="14" dir="t" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_8_0" tl="C0" linkIndex="8" dir="s" state="O"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_8_1" tl="C0" linkIndex="9" dir="s" state="O"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_10_0" tl="C0" linkIndex="10" dir="l" state="o"/>
    <connection from="B0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_11_0" tl="C0" linkIndex="11" dir="t" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_4_1" tl="A1" linkIndex="5" dir="r" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_6_0" tl="A1" linkIndex="6" dir="l" state="o"/>
    <connection from="B1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="t" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_1" tl="B0" linkIndex="1" dir="r" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_2_0" tl="B0" linkIndex="2" dir="l" state="o"/>
    <connection from="B1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_3_0" tl="B0" linkIndex="3" dir="t" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_10_0" tl="B2" linkIndex="10" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_11_0" tl="B2" linkIndex="11" dir="s" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_11_1" tl="B2" linkIndex="12" dir="s" state="O"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_13_0" tl="B2" linkIndex="13" dir="l" state="o"/>
    <connection from="B1B2" to="B2B1" fromLane="1" toLane="1" via=":B2_14_0" tl="B2" linkIndex="14" dir="t" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_15_0" tl="C1" linkIndex="15" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_16_0" tl="C1" linkIndex="16" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_16_1" tl="C1" linkIndex="17" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_18_0" tl="C1" linkIndex="18" dir="l" state="o"/>
    <connection from="B1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_19_0" tl="C1" linkIndex="19" dir="t" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_4_0" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_4_1" tl="A2" linkIndex="5" dir="r" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_6_0" tl="A2" linkIndex="6" dir="l" state="o"/>
    <connection from="B2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_7_0" tl="A2" linkIndex="7" dir="t" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="t" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_10_0" tl="B3" linkIndex="10" dir="r" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_11_0" tl="B3" linkIndex="11" dir="s" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_11_1" tl="B3" linkIndex="12" dir="s" state="O"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_13_0" tl="B3" linkIndex="13" dir="l" state="o"/>
    <connection from="B2B3" to="B3B2" fromLane="1" toLane="1" via=":B3_14_0" tl="B3" linkIndex="14" dir="t" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_15_0" tl="C2" linkIndex="15" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_16_0" tl="C2" linkIndex="16" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_16_1" tl="C2" linkIndex="17" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_18_0" tl="C2" linkIndex="18" dir="l" state="o"/>
    <connection from="B2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_19_0" tl="C2" linkIndex="19" dir="t" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_4_0" tl="A3" linkIndex="4" dir="r" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="1" toLane="1" via=":A3_4_1" tl="A3" linkIndex="5" dir="r" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_6_0" tl="A3" linkIndex="6" dir="l" state="o"/>
    <connection from="B3A3" to="A3B3" fromLane="1" toLane="1" via=":A3_7_0" tl="A3" linkIndex="7" dir="t" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="t" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_10_0" tl="B4" linkIndex="10" dir="r" state="O"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_11_0" tl="B4" linkIndex="11" dir="s" state="O"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_11_1" tl="B4" linkIndex="12" dir="s" state="O"/>
    <connection from="B3B4" to="B4A4" fromLane="1" toLane="1" via=":B4_13_0" tl="B4" linkIndex="13" dir="l" state="o"/>
    <connection from="B3B4" to="B4B3" fromLane="1" toLane="1" via=":B4_14_0" tl="B4" linkIndex="14" dir="t" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_15_0" tl="C3" linkIndex="15" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_16_0" tl="C3" linkIndex="16" dir="s" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_16_1" tl="C3" linkIndex="17" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_18_0" tl="C3" linkIndex="18" dir="l" state="o"/>
    <connection from="B3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_19_0" tl="C3" linkIndex="19" dir="t" state="o"/>
    <connection from="B4A4" to="A4A5" fromLane="0" toLane="0" via=":A4_4_0" tl="A4" linkIndex="4" dir="r" state="o"/>
    <connection from="B4A4" to="A4A5" fromLane="1" toLane="1" via=":A4_4_1" tl="A4" linkIndex="5" dir="r" state="o"/>
    <connection from="B4A4" to="A4A3" fromLane="1" toLane="1" via=":A4_6_0" tl="A4" linkIndex="6" dir="l" state="o"/>
    <connection from="B4A4" to="A4B4" fromLane="1" toLane="1" via=":A4_7_0" tl="A4" linkIndex="7" dir="t" state="o"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="O"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_1" tl="B3" linkIndex="2" dir="s" state="O"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="l" state="o"/>
    <connection from="B4B3" to="B3B4" fromLane="1" toLane="1" via=":B3_4_0" tl="B3" linkIndex="4" dir="t" state="o"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_10_0" tl="B5" linkIndex="10" dir="r" state="O"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_11_0" tl="B5" linkIndex="11" dir="s" state="O"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1" via=":B5_11_1" tl="B5" linkIndex="12" dir="s" state="O"/>
    <connection from="B4B5" to="B5A5" fromLane="1" toLane="1" via=":B5_13_0" tl="B5" linkIndex="13" dir="l" state="o"/>
    <connection from="B4B5" to="B5B4" fromLane="1" toLane="1" via=":B5_14_0" tl="B5" linkIndex="14" dir="t" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_15_0" tl="C4" linkIndex="15" dir="r" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_16_0" tl="C4" linkIndex="16" dir="s" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_16_1" tl="C4" linkIndex="17" dir="s" state="o"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_18_0" tl="C4" linkIndex="18" dir="l" state="o"/>
    <connection from="B4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_19_0" tl="C4" linkIndex="19" dir="t" state="o"/>
    <connection from="B5A5" to="A5A6" fromLane="0" toLane="0" via=":A5_4_0" tl="A5" linkIndex="4" dir="r" state="o"/>
    <connection from="B5A5" to="A5A6" fromLane="1" toLane="1" via=":A5_4_1" tl="A5" linkIndex="5" dir="r" state="o"/>
    <connection from="B5A5" to="A5A4" fromLane="1" toLane="1" via=":A5_6_0" tl="A5" linkIndex="6" dir="l" state="o"/>
    <connection from="B5A5" to="A5B5" fromLane="1" toLane="1" via=":A5_7_0" tl="A5" linkIndex="7" dir="t" state="o"/>
    <connection from="B5B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="O"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_1_0" tl="B4" linkIndex="1" dir="s" state="O"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_1_1" tl="B4" linkIndex="2" dir="s" state="O"/>
    <connection from="B5B4" to="B4C4" fromLane="1" toLane="1" via=":B4_3_0" tl="B4" linkIndex="3" dir="l" state="o"/>
    <connection from="B5B4" to="B4B5" fromLane="1" toLane="1" via=":B4_4_0" tl="B4" linkIndex="4" dir="t" state="o"/>
    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0" via=":B6_10_0" tl="B6" linkIndex="10" dir="r" state="O"/>
    <connection from="B5B6" to="B6B7" fromLane="0" toLane="0" via=":B6_11_0" tl="B6" linkIndex="11" dir="s" state="O"/>
    <connection from="B5B6" to="B6B7" fromLane="1" toLane="1" via=":B6_11_1" tl="B6" linkIndex="12" dir="s" state="O"/>
    <connection from="B5B6" to="B6A6" fromLane="1" toLane="1" via=":B6_13_0" tl="B6" linkIndex="13" dir="l" state="o"/>
    <connection from="B5B6" to="B6B5" fromLane="1" toLane="1" via=":B6_14_0" tl="B6" linkIndex="14" dir="t" state="o"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_15_0" tl="C5" linkIndex="15" dir="r" state="o"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_16_0" tl="C5" linkIndex="16" dir="s" state="o"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_16_1" tl="C5" linkIndex="17" dir="s" state="o"/>
    <connection from="B5C5" to="C5C6" fromLane="1" toLane="1" via=":C5_18_0" tl="C5" linkIndex="18" dir="l" state="o"/>
    <connection from="B5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_19_0" tl="C5" linkIndex="19" dir="t" state="o"/>
    <connection from="B6A6" to="A6A7" fromLane="0" toLane="0" via=":A6_4_0" tl="A6" linkIndex="4" dir="r" state="o"/>
    <connection from="B6A6" to="A6A7" fromLane="1" toLane="1" via=":A6_4_1" tl="A6" linkIndex="5" dir="r" state="o"/>
    <connection from="B6A6" to="A6A5" fromLane="1" toLane="1" via=":A6_6_0" tl="A6" linkIndex="6" dir="l" state="o"/>
    <connection from="B6A6" to="A6B6" fromLane="1" toLane="1" via=":A6_7_0" tl="A6" linkIndex="7" dir="t" state="o"/>
    <connection from="B6B5" to="B5A5" fromLane="0" toLane="0" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="O"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_1_0" tl="B5" linkIndex="1" dir="s" state="O"/>
    <connection from="B6B5" to="B5B4" fromLane="1" toLane="1" via=":B5_1_1" tl="B5" linkIndex="2" dir="s" state="O"/>
    <connection from="B6B5" to="B5C5" fromLane="1" toLane="1" via=":B5_3_0" tl="B5" linkIndex="3" dir="l" state="o"/>
    <connection from="B6B5" to="B5B6" fromLane="1" toLane="1" via=":B5_4_0" tl="B5" linkIndex="4" dir="t" state="o"/>
    <connection from="B6B7" to="B7C7" fromLane="0" toLane="0" via=":B7_4_0" tl="B7" linkIndex="4" dir="r" state="o"/>
    <connection from="B6B7" to="B7C7" fromLane="1" toLane="1" via=":B7_4_1" tl="B7" linkIndex="5" dir="r" state="o"/>
    <connection from="B6B7" to="B7A7" fromLane="1" toLane="1" via=":B7_6_0" tl="B7" linkIndex="6" dir="l" state="o"/>
    <connection from="B6B7" to="B7B6" fromLane="1" toLane="1" via=":B7_7_0" tl="B7" linkIndex="7" dir="t" state="o"/>
    <connection from="B6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_15_0" tl="C6" linkIndex="15" dir="r" state="o"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_16_0" tl="C6" linkIndex="16" dir="s" state="o"/>
    <connection from="B6C6" to="C6D6" fromLane="1" toLane="1" via=":C6_16_1" tl="C6" linkIndex="17" dir="s" state="o"/>
    <connection from="B6C6" to="C6C7" fromLane="1" toLane="1" via=":C6_18_0" tl="C6" linkIndex="18" dir="l" state="o"/>
    <connection from="B6C6" to="C6B6" fromLane="1" toLane="1" via=":C6_19_0" tl="C6" linkIndex="19" dir="t" state="o"/>
    <connection from="B7A7" to="A7A6" fromLane="0" toLane="0" via=":A7_0_0" tl="A7" linkIndex="0" dir="l" state="O"/>
    <connection from="B7A7" to="A7A6" fromLane="1" toLane="1" via=":A7_0_1" tl="A7" linkIndex="1" dir="l" state="O"/>
    <connection from="B7B6" to="B6A6" fromLane="0" toLane="0" via=":B6_0_0" tl="B6" linkIndex="0" dir="r" state="O"/>
    <connection from="B7B6" to="B6B5" fromLane="0" toLane="0" via=":B6_1_0" tl="B6" linkIndex="1" dir="s" state="O"/>
    <connection from="B7B6" to="B6B5" fromLane="1" toLane="1" via=":B6_1_1" tl="B6" linkIndex="2" dir="s" state="O"/>
    <connection from="B7B6" to="B6C6" fromLane="1" toLane="1" via=":B6_3_0" tl="B6" linkIndex="3" dir="l" state="o"/>
    <connection from="B7B6" to="B6B7" fromLane="1" toLane="1" via=":B6_4_0" tl="B6" linkIndex="4" dir="t" state="o"/>
    <connection from="B7C7" to="C7C6" fromLane="0" toLane="0" via=":C7_8_0" tl="C7" linkIndex="8" dir="r" state="O"/>
    <connection from="B7C7" to="C7D7" fromLane="0" toLane="0" via=":C7_9_0" tl="C7" linkIndex="9" dir="s" state="O"/>
    <connection from="B7C7" to="C7D7" fromLane="1" toLane="1" via=":C7_9_1" tl="C7" linkIndex="10" dir="s" state="O"/>
    <connection from="B7C7" to="C7B7" fromLane="1" toLane="1" via=":C7_11_0" tl="C7" linkIndex="11" dir="t" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="r" state="O"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_5_0" tl="B0" linkIndex="5" dir="s" state="O"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_1" tl="B0" linkIndex="6" dir="s" state="O"/>
    <connection from="C0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_7_0" tl="B0" linkIndex="7" dir="t" state="o"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_10_0" tl="C1" linkIndex="10" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_11_0" tl="C1" linkIndex="11" dir="s" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_11_1" tl="C1" linkIndex="12" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="l" state="o"/>
    <connection from="C0C1" to="C1C0" fromLane="1" toLane="1" via=":C1_14_0" tl="C1" linkIndex="14" dir="t" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_8_0" tl="D0" linkIndex="8" dir="s" state="O"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_8_1" tl="D0" linkIndex="9" dir="s" state="O"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_10_0" tl="D0" linkIndex="10" dir="l" state="o"/>
    <connection from="C0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_11_0" tl="D0" linkIndex="11" dir="t" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_6_1" tl="B1" linkIndex="7" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="C1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="t" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_1" tl="C0" linkIndex="1" dir="r" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_2_0" tl="C0" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C0" to="C0C1" fromLane="1" toLane="1" via=":C0_3_0" tl="C0" linkIndex="3" dir="t" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_10_0" tl="C2" linkIndex="10" dir="r" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_11_0" tl="C2" linkIndex="11" dir="s" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_11_1" tl="C2" linkIndex="12" dir="s" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="l" state="o"/>
    <connection from="C1C2" to="C2C1" fromLane="1" toLane="1" via=":C2_14_0" tl="C2" linkIndex="14" dir="t" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_15_0" tl="D1" linkIndex="15" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_16_0" tl="D1" linkIndex="16" dir="s" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_16_1" tl="D1" linkIndex="17" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_18_0" tl="D1" linkIndex="18" dir="l" state="o"/>
    <connection from="C1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_19_0" tl="D1" linkIndex="19" dir="t" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_5_0" tl="B2" linkIndex="5" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_6_0" tl="B2" linkIndex="6" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_6_1" tl="B2" linkIndex="7" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="C2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="t" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="C2C1" to="C1C2" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="t" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_10_0" tl="C3" linkIndex="10" dir="r" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_11_0" tl="C3" linkIndex="11" dir="s" state="O"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_11_1" tl="C3" linkIndex="12" dir="s" state="O"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_13_0" tl="C3" linkIndex="13" dir="l" state="o"/>
    <connection from="C2C3" to="C3C2" fromLane="1" toLane="1" via=":C3_14_0" tl="C3" linkIndex="14" dir="t" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_15_0" tl="D2" linkIndex="15" dir="r" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_16_0" tl="D2" linkIndex="16" dir="s" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_16_1" tl="D2" linkIndex="17" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_18_0" tl="D2" linkIndex="18" dir="l" state="o"/>
    <connection from="C2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_19_0" tl="D2" linkIndex="19" dir="t" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_6_0" tl="B3" linkIndex="6" dir="s" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_6_1" tl="B3" linkIndex="7" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_8_0" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="C3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_9_0" tl="B3" linkIndex="9" dir="t" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="C3C2" to="C2C3" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="t" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_10_0" tl="C4" linkIndex="10" dir="r" state="O"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_11_0" tl="C4" linkIndex="11" dir="s" state="O"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_11_1" tl="C4" linkIndex="12" dir="s" state="O"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_13_0" tl="C4" linkIndex="13" dir="l" state="o"/>
    <connection from="C3C4" to="C4C3" fromLane="1" toLane="1" via=":C4_14_0" tl="C4" linkIndex="14" dir="t" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_15_0" tl="D3" linkIndex="15" dir="r" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_16_0" tl="D3" linkIndex="16" dir="s" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_16_1" tl="D3" linkIndex="17" dir="s" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_18_0" tl="D3" linkIndex="18" dir="l" state="o"/>
    <connection from="C3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_19_0" tl="D3" linkIndex="19" dir="t" state="o"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="r" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_6_0" tl="B4" linkIndex="6" dir="s" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_6_1" tl="B4" linkIndex="7" dir="s" state="o"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_8_0" tl="B4" linkIndex="8" dir="l" state="o"/>
    <connection from="C4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_9_0" tl="B4" linkIndex="9" dir="t" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="O"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="l" state="o"/>
    <connection from="C4C3" to="C3C4" fromLane="1" toLane="1" via=":C3_4_0" tl="C3" linkIndex="4" dir="t" state="o"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_10_0" tl="C5" linkIndex="10" dir="r" state="O"/>
    <connection from="C4C5" to="C5C6" fromLane="0" toLane="0" via=":C5_11_0" tl="C5" linkIndex="11" dir="s" state="O"/>
    <connection from="C4C5" to="C5C6" fromLane="1" toLane="1" via=":C5_11_1" tl="C5" linkIndex="12" dir="s" state="O"/>
    <connection from="C4C5" to="C5B5" fromLane="1" toLane="1" via=":C5_13_0" tl="C5" linkIndex="13" dir="l" state="o"/>
    <connection from="C4C5" to="C5C4" fromLane="1" toLane="1" via=":C5_14_0" tl="C5" linkIndex="14" dir="t" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_15_0" tl="D4" linkIndex="15" dir="r" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_16_0" tl="D4" linkIndex="16" dir="s" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_16_1" tl="D4" linkIndex="17" dir="s" state="o"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_18_0" tl="D4" linkIndex="18" dir="l" state="o"/>
    <connection from="C4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_19_0" tl="D4" linkIndex="19" dir="t" state="o"/>
    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_5_0" tl="B5" linkIndex="5" dir="r" state="o"/>
    <connection from="C5B5" to="B5A5" fromLane="0" toLane="0" via=":B5_6_0" tl="B5" linkIndex="6" dir="s" state="o"/>
    <connection from="C5B5" to="B5A5" fromLane="1" toLane="1" via=":B5_6_1" tl="B5" linkIndex="7" dir="s" state="o"/>
    <connection from="C5B5" to="B5B4" fromLane="1" toLane="1" via=":B5_8_0" tl="B5" linkIndex="8" dir="l" state="o"/>
    <connection from="C5B5" to="B5C5" fromLane="1" toLane="1" via=":B5_9_0" tl="B5" linkIndex="9" dir="t" state="o"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="O"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_1_0" tl="C4" linkIndex="1" dir="s" state="O"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_1_1" tl="C4" linkIndex="2" dir="s" state="O"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1" via=":C4_3_0" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="C5C4" to="C4C5" fromLane="1" toLane="1" via=":C4_4_0" tl="C4" linkIndex="4" dir="t" state="o"/>
    <connection from="C5C6" to="C6D6" fromLane="0" toLane="0" via=":C6_10_0" tl="C6" linkIndex="10" dir="r" state="O"/>
    <connection from="C5C6" to="C6C7" fromLane="0" toLane="0" via=":C6_11_0" tl="C6" linkIndex="11" dir="s" state="O"/>
    <connection from="C5C6" to="C6C7" fromLane="1" toLane="1" via=":C6_11_1" tl="C6" linkIndex="12" dir="s" state="O"/>
    <connection from="C5C6" to="C6B6" fromLane="1" toLane="1" via=":C6_13_0" tl="C6" linkIndex="13" dir="l" state="o"/>
    <connection from="C5C6" to="C6C5" fromLane="1" toLane="1" via=":C6_14_0" tl="C6" linkIndex="14" dir="t" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_15_0" tl="D5" linkIndex="15" dir="r" state="o"/>
    <connection from="C5D5" to="D5E5" fromLane="0" toLane="0" via=":D5_16_0" tl="D5" linkIndex="16" dir="s" state="o"/>
    <connection from="C5D5" to="D5E5" fromLane="1" toLane="1" via=":D5_16_1" tl="D5" linkIndex="17" dir="s" state="o"/>
    <connection from="C5D5" to="D5D6" fromLane="1" toLane="1" via=":D5_18_0" tl="D5" linkIndex="18" dir="l" state="o"/>
    <connection from="C5D5" to="D5C5" fromLane="1" toLane="1" via=":D5_19_0" tl="D5" linkIndex="19" dir="t" state="o"/>
    <connection from="C6B6" to="B6B7" fromLane="0" toLane="0" via=":B6_5_0" tl="B6" linkIndex="5" dir="r" state="o"/>
    <connection from="C6B6" to="B6A6" fromLane="0" toLane="0" via=":B6_6_0" tl="B6" linkIndex="6" dir="s" state="o"/>
    <connection from="C6B6" to="B6A6" fromLane="1" toLane="1" via=":B6_6_1" tl="B6" linkIndex="7" dir="s" state="o"/>
    <connection from="C6B6" to="B6B5" fromLane="1" toLane="1" via=":B6_8_0" tl="B6" linkIndex="8" dir="l" state="o"/>
    <connection from="C6B6" to="B6C6" fromLane="1" toLane="1" via=":B6_9_0" tl="B6" linkIndex="9" dir="t" state="o"/>
    <connection from="C6C5" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="O"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_1_0" tl="C5" linkIndex="1" dir="s" state="O"/>
    <connection from="C6C5" to="C5C4" fromLane="1" toLane="1" via=":C5_1_1" tl="C5" linkIndex="2" dir="s" state="O"/>
    <connection from="C6C5" to="C5D5" fromLane="1" toLane="1" via=":C5_3_0" tl="C5" linkIndex="3" dir="l" state="o"/>
    <connection from="C6C5" to="C5C6" fromLane="1" toLane="1" via=":C5_4_0" tl="C5" linkIndex="4" dir="t" state="o"/>
    <connection from="C6C7" to="C7D7" fromLane="0" toLane="0" via=":C7_4_0" tl="C7" linkIndex="4" dir="r" state="o"/>
    <connection from="C6C7" to="C7D7" fromLane="1" toLane="1" via=":C7_4_1" tl="C7" linkIndex="5" dir="r" state="o"/>
    <connection from="C6C7" to="C7B7" fromLane="1" toLane="1" via=":C7_6_0" tl="C7" linkIndex="6" dir="l" state="o"/>
    <connection from="C6C7" to="C7C6" fromLane="1" toLane="1" via=":C7_7_0" tl="C7" linkIndex="7" dir="t" state="o"/>
    <connection from="C6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_15_0" tl="D6" linkIndex="15" dir="r" state="o"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="0" via=":D6_16_0" tl="D6" linkIndex="16" dir="s" state="o"/>
    <connection from="C6D6" to="D6E6" fromLane="1" toLane="1" via=":D6_16_1" tl="D6" linkIndex="17" dir="s" state="o"/>
    <connection from="C6D6" to="D6D7" fromLane="1" toLane="1" via=":D6_18_0" tl="D6" linkIndex="18" dir="l" state="o"/>
    <connection from="C6D6" to="D6C6" fromLane="1" toLane="1" via=":D6_19_0" tl="D6" linkIndex="19" dir="t" state="o"/>
    <connection from="C7B7" to="B7A7" fromLane="0" toLane="0" via=":B7_0_0" tl="B7" linkIndex="0" dir="s" state="O"/>
    <connection from="C7B7" to="B7A7" fromLane="1" toLane="1" via=":B7_0_1" tl="B7" linkIndex="1" dir="s" state="O"/>
    <connection from="C7B7" to="B7B6" fromLane="1" toLane="1" via=":B7_2_0" tl="B7" linkIndex="2" dir="l" state="o"/>
    <connection from="C7B7" to="B7C7" fromLane="1" toLane="1" via=":B7_3_0" tl="B7" linkIndex="3" dir="t" state="o"/>
    <connection from="C7C6" to="C6B6" fromLane="0" toLane="0" via=":C6_0_0" tl="C6" linkIndex="0" dir="r" state="O"/>
    <connection from="C7C6" to="C6C5" fromLane="0" toLane="0" via=":C6_1_0" tl="C6" linkIndex="1" dir="s" state="O"/>
    <connection from="C7C6" to="C6C5" fromLane="1" toLane="1" via=":C6_1_1" tl="C6" linkIndex="2" dir="s" state="O"/>
    <connection from="C7C6" to="C6D6" fromLane="1" toLane="1" via=":C6_3_0" tl="C6" linkIndex="3" dir="l" state="o"/>
    <connection from="C7C6" to="C6C7" fromLane="1" toLane="1" via=":C6_4_0" tl="C6" linkIndex="4" dir="t" state="o"/>
    <connection from="C7D7" to="D7D6" fromLane="0" toLane="0" via=":D7_8_0" tl="D7" linkIndex="8" dir="r" state="O"/>
    <connection from="C7D7" to="D7E7" fromLane="0" toLane="0" via=":D7_9_0" tl="D7" linkIndex="9" dir="s" state="O"/>
    <connection from="C7D7" to="D7E7" fromLane="1" toLane="1" via=":D7_9_1" tl="D7" linkIndex="10" dir="s" state="O"/>
    <connection from="C7D7" to="D7C7" fromLane="1" toLane="1" via=":D7_11_0" tl="D7" linkIndex="11" dir="t" state="o"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="r" state="O"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_5_0" tl="C0" linkIndex="5" dir="s" state="O"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_5_1" tl="C0" linkIndex="6" dir="s" state="O"/>
    <connection from="D0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_7_0" tl="C0" linkIndex="7" dir="t" state="o"/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_10_0" tl="D1" linkIndex="10" dir="r" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_11_0" tl="D1" linkIndex="11" dir="s" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_11_1" tl="D1" linkIndex="12" dir="s" state="O"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_13_0" tl="D1" linkIndex="13" dir="l" state="o"/>
    <connection from="D0D1" to="D1D0" fromLane="1" toLane="1" via=":D1_14_0" tl="D1" linkIndex="14" dir="t" state="o"/>
    <connection from="D0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_2_0" tl="E0" linkIndex="2" dir="l" state="O"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_2_1" tl="E0" linkIndex="3" dir="l" state="O"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_6_0" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_6_1" tl="C1" linkIndex="7" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="D1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="t" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_1" tl="D0" linkIndex="1" dir="r" state="o"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1" via=":D0_2_0" tl="D0" linkIndex="2" dir="l" state="o"/>
    <connection from="D1D0" to="D0D1" fromLane="1" toLane="1" via=":D0_3_0" tl="D0" linkIndex="3" dir="t" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_10_0" tl="D2" linkIndex="10" dir="r" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_11_0" tl="D2" linkIndex="11" dir="s" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_11_1" tl="D2" linkIndex="12" dir="s" state="O"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_13_0" tl="D2" linkIndex="13" dir="l" state="o"/>
    <connection from="D1D2" to="D2D1" fromLane="1" toLane="1" via=":D2_14_0" tl="D2" linkIndex="14" dir="t" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_8_0" tl="E1" linkIndex="8" dir="r" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_8_1" tl="E1" linkIndex="9" dir="r" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_10_0" tl="E1" linkIndex="10" dir="l" state="o"/>
    <connection from="D1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_11_0" tl="E1" linkIndex="11" dir="t" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_5_0" tl="C2" linkIndex="5" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_6_0" tl="C2" linkIndex="6" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_6_1" tl="C2" linkIndex="7" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="D2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="t" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D1" to="D1D2" fromLane="1" toLane="1" via=":D1_4_0" tl="D1" linkIndex="4" dir="t" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_10_0" tl="D3" linkIndex="10" dir="r" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_11_0" tl="D3" linkIndex="11" dir="s" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_11_1" tl="D3" linkIndex="12" dir="s" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_13_0" tl="D3" linkIndex="13" dir="l" state="o"/>
    <connection from="D2D3" to="D3D2" fromLane="1" toLane="1" via=":D3_14_0" tl="D3" linkIndex="14" dir="t" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_8_0" tl="E2" linkIndex="8" dir="r" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_8_1" tl="E2" linkIndex="9" dir="r" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_10_0" tl="E2" linkIndex="10" dir="l" state="o"/>
    <connection from="D2E2" to="E2D2" fromLane="1" toLane="1" via=":E2_11_0" tl="E2" linkIndex="11" dir="t" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_5_0" tl="C3" linkIndex="5" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_6_0" tl="C3" linkIndex="6" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_6_1" tl="C3" linkIndex="7" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="l" state="o"/>
    <connection from="D3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="t" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="O"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="l" state="o"/>
    <connection from="D3D2" to="D2D3" fromLane="1" toLane="1" via=":D2_4_0" tl="D2" linkIndex="4" dir="t" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_10_0" tl="D4" linkIndex="10" dir="r" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_11_0" tl="D4" linkIndex="11" dir="s" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_11_1" tl="D4" linkIndex="12" dir="s" state="O"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_13_0" tl="D4" linkIndex="13" dir="l" state="o"/>
    <connection from="D3D4" to="D4D3" fromLane="1" toLane="1" via=":D4_14_0" tl="D4" linkIndex="14" dir="t" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_8_0" tl="E3" linkIndex="8" dir="r" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_8_1" tl="E3" linkIndex="9" dir="r" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_10_0" tl="E3" linkIndex="10" dir="l" state="o"/>
    <connection from="D3E3" to="E3D3" fromLane="1" toLane="1" via=":E3_11_0" tl="E3" linkIndex="11" dir="t" state="o"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_5_0" tl="C4" linkIndex="5" dir="r" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_6_0" tl="C4" linkIndex="6" dir="s" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_6_1" tl="C4" linkIndex="7" dir="s" state="o"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_8_0" tl="C4" linkIndex="8" dir="l" state="o"/>
    <connection from="D4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_9_0" tl="C4" linkIndex="9" dir="t" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_1" tl="D3" linkIndex="2" dir="s" state="O"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="1" via=":D3_3_0" tl="D3" linkIndex="3" dir="l" state="o"/>
    <connection from="D4D3" to="D3D4" fromLane="1" toLane="1" via=":D3_4_0" tl="D3" linkIndex="4" dir="t" state="o"/>
    <connection from="D4D5" to="D5E5" fromLane="0" toLane="0" via=":D5_10_0" tl="D5" linkIndex="10" dir="r" state="O"/>
    <connection from="D4D5" to="D5D6" fromLane="0" toLane="0" via=":D5_11_0" tl="D5" linkIndex="11" dir="s" state="O"/>
    <connection from="D4D5" to="D5D6" fromLane="1" toLane="1" via=":D5_11_1" tl="D5" linkIndex="12" dir="s" state="O"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1" via=":D5_13_0" tl="D5" linkIndex="13" dir="l" state="o"/>
    <connection from="D4D5" to="D5D4" fromLane="1" toLane="1" via=":D5_14_0" tl="D5" linkIndex="14" dir="t" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_8_0" tl="E4" linkIndex="8" dir="r" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_8_1" tl="E4" linkIndex="9" dir="r" state="o"/>
    <connection from="D4E4" to="E4E5" fromLane="1" toLane="1" via=":E4_10_0" tl="E4" linkIndex="10" dir="l" state="o"/>
    <connection from="D4E4" to="E4D4" fromLane="1" toLane="1" via=":E4_11_0" tl="E4" linkIndex="11" dir="t" state="o"/>
    <connection from="D5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_5_0" tl="C5" linkIndex="5" dir="r" state="o"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_6_0" tl="C5" linkIndex="6" dir="s" state="o"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_6_1" tl="C5" linkIndex="7" dir="s" state="o"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_8_0" tl="C5" linkIndex="8" dir="l" state="o"/>
    <connection from="D5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_9_0" tl="C5" linkIndex="9" dir="t" state="o"/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="O"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_1_0" tl="D4" linkIndex="1" dir="s" state="O"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_1_1" tl="D4" linkIndex="2" dir="s" state="O"/>
    <connection from="D5D4" to="D4E4" fromLane="1" toLane="1" via=":D4_3_0" tl="D4" linkIndex="3" dir="l" state="o"/>
    <connection from="D5D4" to="D4D5" fromLane="1" toLane="1" via=":D4_4_0" tl="D4" linkIndex="4" dir="t" state="o"/>
    <connection from="D5D6" to="D6E6" fromLane="0" toLane="0" via=":D6_10_0" tl="D6" linkIndex="10" dir="r" state="O"/>
    <connection from="D5D6" to="D6D7" fromLane="0" toLane="0" via=":D6_11_0" tl="D6" linkIndex="11" dir="s" state="O"/>
    <connection from="D5D6" to="D6D7" fromLane="1" toLane="1" via=":D6_11_1" tl="D6" linkIndex="12" dir="s" state="O"/>
    <connection from="D5D6" to="D6C6" fromLane="1" toLane="1" via=":D6_13_0" tl="D6" linkIndex="13" dir="l" state="o"/>
    <connection from="D5D6" to="D6D5" fromLane="1" toLane="1" via=":D6_14_0" tl="D6" linkIndex="14" dir="t" state="o"/>
    <connection from="D5E5" to="E5E4" fromLane="0" toLane="0" via=":E5_8_0" tl="E5" linkIndex="8" dir="r" state="o"/>
    <connection from="D5E5" to="E5E4" fromLane="1" toLane="1" via=":E5_8_1" tl="E5" linkIndex="9" dir="r" state="o"/>
    <connection from="D5E5" to="E5E6" fromLane="1" toLane="1" via=":E5_10_0" tl="E5" linkIndex="10" dir="l" state="o"/>
    <connection from="D5E5" to="E5D5" fromLane="1" toLane="1" via=":E5_11_0" tl="E5" linkIndex="11" dir="t" state="o"/>
    <connection from="D6C6" to="C6C7" fromLane="0" toLane="0" via=":C6_5_0" tl="C6" linkIndex="5" dir="r" state="o"/>
    <connection from="D6C6" to="C6B6" fromLane="0" toLane="0" via=":C6_6_0" tl="C6" linkIndex="6" dir="s" state="o"/>
    <connection from="D6C6" to="C6B6" fromLane="1" toLane="1" via=":C6_6_1" tl="C6" linkIndex="7" dir="s" state="o"/>
    <connection from="D6C6" to="C6C5" fromLane="1" toLane="1" via=":C6_8_0" tl="C6" linkIndex="8" dir="l" state="o"/>
    <connection from="D6C6" to="C6D6" fromLane="1" toLane="1" via=":C6_9_0" tl="C6" linkIndex="9" dir="t" state="o"/>
    <connection from="D6D5" to="D5C5" fromLane="0" toLane="0" via=":D5_0_0" tl="D5" linkIndex="0" dir="r" state="O"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0" via=":D5_1_0" tl="D5" linkIndex="1" dir="s" state="O"/>
    <connection from="D6D5" to="D5D4" fromLane="1" toLane="1" via=":D5_1_1" tl="D5" linkIndex="2" dir="s" state="O"/>
    <connection from="D6D5" to="D5E5" fromLane="1" toLane="1" via=":D5_3_0" tl="D5" linkIndex="3" dir="l" state="o"/>
    <connection from="D6D5" to="D5D6" fromLane="1" toLane="1" via=":D5_4_0" tl="D5" linkIndex="4" dir="t" state="o"/>
    <connection from="D6D7" to="D7E7" fromLane="0" toLane="0" via=":D7_4_0" tl="D7" linkIndex="4" dir="r" state="o"/>
    <connection from="D6D7" to="D7E7" fromLane="1" toLane="1" via=":D7_4_1" tl="D7" linkIndex="5" dir="r" state="o"/>
    <connection from="D6D7" to="D7C7" fromLane="1" toLane="1" via=":D7_6_0" tl="D7" linkIndex="6" dir="l" state="o"/>
    <connection from="D6D7" to="D7D6" fromLane="1" toLane="1" via=":D7_7_0" tl="D7" linkIndex="7" dir="t" state="o"/>
    <connection from="D6E6" to="E6E5" fromLane="0" toLane="0" via=":E6_8_0" tl="E6" linkIndex="8" dir="r" state="o"/>
    <connection from="D6E6" to="E6E5" fromLane="1" toLane="1" via=":E6_8_1" tl="E6" linkIndex="9" dir="r" state="o"/>
    <connection from="D6E6" to="E6E7" fromLane="1" toLane="1" via=":E6_10_0" tl="E6" linkIndex="10" dir="l" state="o"/>
    <connection from="D6E6" to="E6D6" fromLane="1" toLane="1" via=":E6_11_0" tl="E6" linkIndex="11" dir="t" state="o"/>
    <connection from="D7C7" to="C7B7" fromLane="0" toLane="0" via=":C7_0_0" tl="C7" linkIndex="0" dir="s" state="O"/>
    <connection from="D7C7" to="C7B7" fromLane="1" toLane="1" via=":C7_0_1" tl="C7" linkIndex="1" dir="s" state="O"/>
    <connection from="D7C7" to="C7C6" fromLane="1" toLane="1" via=":C7_2_0" tl="C7" linkIndex="2" dir="l" state="o"/>
    <connection from="D7C7" to="C7D7" fromLane="1" toLane="1" via=":C7_3_0" tl="C7" linkIndex="3" dir="t" state="o"/>
    <connection from="D7D6" to="D6C6" fromLane="0" toLane="0" via=":D6_0_0" tl="D6" linkIndex="0" dir="r" state="O"/>
    <connection from="D7D6" to="D6D5" fromLane="0" toLane="0" via=":D6_1_0" tl="D6" linkIndex="1" dir="s" state="O"/>
    <connection from="D7D6" to="D6D5" fromLane="1" toLane="1" via=":D6_1_1" tl="D6" linkIndex="2" dir="s" state="O"/>
    <connection from="D7D6" to="D6E6" fromLane="1" toLane="1" via=":D6_3_0" tl="D6" linkIndex="3" dir="l" state="o"/>
    <connection from="D7D6" to="D6D7" fromLane="1" toLane="1" via=":D6_4_0" tl="D6" linkIndex="4" dir="t" state="o"/>
    <connection from="D7E7" to="E7E6" fromLane="0" toLane="0" via=":E7_2_0" tl="E7" linkIndex="2" dir="r" state="O"/>
    <connection from="D7E7" to="E7E6" fromLane="1" toLane="1" via=":E7_2_1" tl="E7" linkIndex="3" dir="r" state="O"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_4_0" tl="D0" linkIndex="4" dir="r" state="O"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_5_0" tl="D0" linkIndex="5" dir="s" state="O"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_5_1" tl="D0" linkIndex="6" dir="s" state="O"/>
    <connection from="E0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_7_0" tl="D0" linkIndex="7" dir="t" state="o"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_4_0" tl="E1" linkIndex="4" dir="s" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_4_1" tl="E1" linkIndex="5" dir="s" state="O"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="1" via=":E1_6_0" tl="E1" linkIndex="6" dir="l" state="o"/>
    <connection from="E0E1" to="E1E0" fromLane="1" toLane="1" via=":E1_7_0" tl="E1" linkIndex="7" dir="t" state="o"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_6_0" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_6_1" tl="D1" linkIndex="7" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_8_0" tl="D1" linkIndex="8" dir="l" state="o"/>
    <connection from="E1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_9_0" tl="D1" linkIndex="9" dir="t" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="O"/>
    <connection from="E1E0" to="E0D0" fromLane="1" toLane="1" via=":E0_0_1" tl="E0" linkIndex="1" dir="r" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_4_0" tl="E2" linkIndex="4" dir="s" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_4_1" tl="E2" linkIndex="5" dir="s" state="O"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1" via=":E2_6_0" tl="E2" linkIndex="6" dir="l" state="o"/>
    <connection from="E1E2" to="E2E1" fromLane="1" toLane="1" via=":E2_7_0" tl="E2" linkIndex="7" dir="t" state="o"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_5_0" tl="D2" linkIndex="5" dir="r" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_6_0" tl="D2" linkIndex="6" dir="s" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_6_1" tl="D2" linkIndex="7" dir="s" state="o"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_8_0" tl="D2" linkIndex="8" dir="l" state="o"/>
    <connection from="E2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_9_0" tl="D2" linkIndex="9" dir="t" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_1" tl="E1" linkIndex="2" dir="s" state="O"/>
    <connection from="E2E1" to="E1E2" fromLane="1" toLane="1" via=":E1_3_0" tl="E1" linkIndex="3" dir="t" state="o"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_4_0" tl="E3" linkIndex="4" dir="s" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_4_1" tl="E3" linkIndex="5" dir="s" state="O"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_6_0" tl="E3" linkIndex="6" dir="l" state="o"/>
    <connection from="E2E3" to="E3E2" fromLane="1" toLane="1" via=":E3_7_0" tl="E3" linkIndex="7" dir="t" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_5_0" tl="D3" linkIndex="5" dir="r" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_6_0" tl="D3" linkIndex="6" dir="s" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_6_1" tl="D3" linkIndex="7" dir="s" state="o"/>
    <connection from="E3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_8_0" tl="D3" linkIndex="8" dir="l" state="o"/>
    <connection from="E3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_9_0" tl="D3" linkIndex="9" dir="t" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_1" tl="E2" linkIndex="2" dir="s" state="O"/>
    <connection from="E3E2" to="E2E3" fromLane="1" toLane="1" via=":E2_3_0" tl="E2" linkIndex="3" dir="t" state="o"/>
    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0" via=":E4_4_0" tl="E4" linkIndex="4" dir="s" state="O"/>
    <connection from="E3E4" to="E4E5" fromLane="1" toLane="1" via=":E4_4_1" tl="E4" linkIndex="5" dir="s" state="O"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1" via=":E4_6_0" tl="E4" linkIndex="6" dir="l" state="o"/>
    <connection from="E3E4" to="E4E3" fromLane="1" toLane="1" via=":E4_7_0" tl="E4" linkIndex="7" dir="t" state="o"/>
    <connection from="E4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_5_0" tl="D4" linkIndex="5" dir="r" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_6_0" tl="D4" linkIndex="6" dir="s" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_6_1" tl="D4" linkIndex="7" dir="s" state="o"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_8_0" tl="D4" linkIndex="8" dir="l" state="o"/>
    <connection from="E4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_9_0" tl="D4" linkIndex="9" dir="t" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_1" tl="E3" linkIndex="2" dir="s" state="O"/>
    <connection from="E4E3" to="E3E4" fromLane="1" toLane="1" via=":E3_3_0" tl="E3" linkIndex="3" dir="t" state="o"/>
    <connection from="E4E5" to="E5E6" fromLane="0" toLane="0" via=":E5_4_0" tl="E5" linkIndex="4" dir="s" state="O"/>
    <connection from="E4E5" to="E5E6" fromLane="1" toLane="1" via=":E5_4_1" tl="E5" linkIndex="5" dir="s" state="O"/>
    <connection from="E4E5" to="E5D5" fromLane="1" toLane="1" via=":E5_6_0" tl="E5" linkIndex="6" dir="l" state="o"/>
    <connection from="E4E5" to="E5E4" fromLane="1" toLane="1" via=":E5_7_0" tl="E5" linkIndex="7" dir="t" state="o"/>
    <connection from="E5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_5_0" tl="D5" linkIndex="5" dir="r" state="o"/>
    <connection from="E5D5" to="D5C5" fromLane="0" toLane="0" via=":D5_6_0" tl="D5" linkIndex="6" dir="s" state="o"/>
    <connection from="E5D5" to="D5C5" fromLane="1" toLane="1" via=":D5_6_1" tl="D5" linkIndex="7" dir="s" state="o"/>
    <connection from="E5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_8_0" tl="D5" linkIndex="8" dir="l" state="o"/>
    <connection from="E5D5" to="D5E5" fromLane="1" toLane="1" via=":D5_9_0" tl="D5" linkIndex="9" dir="t" state="o"/>
    <connection from="E5E4" to="E4D4" fromLane="0" toLane="0" via=":E4_0_0" tl="E4" linkIndex="0" dir="r" state="O"/>
    <connection from="E5E4" to="E4E3" fromLane="0" toLane="0" via=":E4_1_0" tl="E4" linkIndex="1" dir="s" state="O"/>
    <connection from="E5E4" to="E4E3" fromLane="1" toLane="1" via=":E4_1_1" tl="E4" linkIndex="2" dir="s" state="O"/>
    <connection from="E5E4" to="E4E5" fromLane="1" toLane="1" via=":E4_3_0" tl="E4" linkIndex="3" dir="t" state="o"/>
    <connection from="E5E6" to="E6E7" fromLane="0" toLane="0" via=":E6_4_0" tl="E6" linkIndex="4" dir="s" state="O"/>
    <connection from="E5E6" to="E6E7" fromLane="1" toLane="1" via=":E6_4_1" tl="E6" linkIndex="5" dir="s" state="O"/>
    <connection from="E5E6" to="E6D6" fromLane="1" toLane="1" via=":E6_6_0" tl="E6" linkIndex="6" dir="l" state="o"/>
    <connection from="E5E6" to="E6E5" fromLane="1" toLane="1" via=":E6_7_0" tl="E6" linkIndex="7" dir="t" state="o"/>
    <connection from="E6D6" to="D6D7" fromLane="0" toLane="0" via=":D6_5_0" tl="D6" linkIndex="5" dir="r" state="o"/>
    <connection from="E6D6" to="D6C6" fromLane="0" toLane="0" via=":D6_6_0" tl="D6" linkIndex="6" dir="s" state="o"/>
    <connection from="E6D6" to="D6C6" fromLane="1" toLane="1" via=":D6_6_1" tl="D6" linkIndex="7" dir="s" state="o"/>
    <connection from="E6D6" to="D6D5" fromLane="1" toLane="1" via=":D6_8_0" tl="D6" linkIndex="8" dir="l" state="o"/>
    <connection from="E6D6" to="D6E6" fromLane="1" toLane="1" via=":D6_9_0" tl="D6" linkIndex="9" dir="t" state="o"/>
    <connection from="E6E5" to="E5D5" fromLane="0" toLane="0" via=":E5_0_0" tl="E5" linkIndex="0" dir="r" state="O"/>
    <connection from="E6E5" to="E5E4" fromLane="0" toLane="0" via=":E5_1_0" tl="E5" linkIndex="1" dir="s" state="O"/>
    <connection from="E6E5" to="E5E4" fromLane="1" toLane="1" via=":E5_1_1" tl="E5" linkIndex="2" dir="s" state="O"/>
    <connection from="E6E5" to="E5E6" fromLane="1" toLane="1" via=":E5_3_0" tl="E5" linkIndex="3" dir="t" state="o"/>
    <connection from="E6E7" to="E7D7" fromLane="0" toLane="0" via=":E7_0_0" tl="E7" linkIndex="0" dir="l" state="O"/>
    <connection from="E6E7" to="E7D7" fromLane="1" toLane="1" via=":E7_0_1" tl="E7" linkIndex="1" dir="l" state="O"/>
    <connection from="E7D7" to="D7C7" fromLane="0" toLane="0" via=":D7_0_0" tl="D7" linkIndex="0" dir="s" state="O"/>
    <connection from="E7D7" to="D7C7" fromLane="1" toLane="1" via=":D7_0_1" tl="D7" linkIndex="1" dir="s" state="O"/>
    <connection from="E7D7" to="D7D6" fromLane="1" toLane="1" via=":D7_2_0" tl="D7" linkIndex="2" dir="l" state="o"/>
    <connection from="E7D7" to="D7E7" fromLane="1" toLane="1" via=":D7_3_0" tl="D7" linkIndex="3" dir="t" state="o"/>
    <connection from="E7E6" to="E6D6" fromLane="0" toLane="0" via=":E6_0_0" tl="E6" linkIndex="0" dir="r" state="O"/>
    <connection from="E7E6" to="E6E5" fromLane="0" toLane="0" via=":E6_1_0" tl="E6" linkIndex="1" dir="s" state="O"/>
    <connection from="E7E6" to="E6E5" fromLane="1" toLane="1" via=":E6_1_1" tl="E6" linkIndex="2" dir="s" state="O"/>
    <connection from="E7E6" to="E6E7" fromLane="1" toLane="1" via=":E6_3_0" tl="E6" linkIndex="3" dir="t" state="o"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" via=":A1_12_0" dir="l" state="m"/>
    <connection from=":A1_12" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="1" via=":A1_13_0" dir="t" state="m"/>
    <connection from=":A1_13" to="A1A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_6" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_7" to="A1B1" fromLane="0" toLane="1" via=":A1_14_0" dir="t" state="m"/>
    <connection from=":A1_14" to="A1B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1A0" fromLane="0" toLane="1" via=":A1_15_0" dir="t" state="m"/>
    <connection from=":A1_15" to="A1A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="1" via=":A2_12_0" dir="l" state="m"/>
    <connection from=":A2_12" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_3" to="A2A3" fromLane="0" toLane="1" via=":A2_13_0" dir="t" state="m"/>
    <connection from=":A2_13" to="A2A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A2_6" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_7" to="A2B2" fromLane="0" toLane="1" via=":A2_14_0" dir="t" state="m"/>
    <connection from=":A2_14" to="A2B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_11" to="A2A1" fromLane="0" toLane="1" via=":A2_15_0" dir="t" state="m"/>
    <connection from=":A2_15" to="A2A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="1" via=":A3_12_0" dir="l" state="m"/>
    <connection from=":A3_12" to="A3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_3" to="A3A4" fromLane="0" toLane="1" via=":A3_13_0" dir="t" state="m"/>
    <connection from=":A3_13" to="A3A4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A3_4" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_4" to="A3A4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A3_6" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_7" to="A3B3" fromLane="0" toLane="1" via=":A3_14_0" dir="t" state="m"/>
    <connection from=":A3_14" to="A3B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A3_8" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_9" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_9" to="A3A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_11" to="A3A2" fromLane="0" toLane="1" via=":A3_15_0" dir="t" state="m"/>
    <connection from=":A3_15" to="A3A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_2" to="A4B4" fromLane="0" toLane="1" via=":A4_12_0" dir="l" state="m"/>
    <connection from=":A4_12" to="A4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_3" to="A4A5" fromLane="0" toLane="1" via=":A4_13_0" dir="t" state="m"/>
    <connection from=":A4_13" to="A4A5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A4_4" to="A4A5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_4" to="A4A5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A4_6" to="A4A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_7" to="A4B4" fromLane="0" toLane="1" via=":A4_14_0" dir="t" state="m"/>
    <connection from=":A4_14" to="A4B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A4_8" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_9" to="A4A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_9" to="A4A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_11" to="A4A3" fromLane="0" toLane="1" via=":A4_15_0" dir="t" state="m"/>
    <connection from=":A4_15" to="A4A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A5_2" to="A5B5" fromLane="0" toLane="1" via=":A5_12_0" dir="l" state="m"/>
    <connection from=":A5_12" to="A5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A5_3" to="A5A6" fromLane="0" toLane="1" via=":A5_13_0" dir="t" state="m"/>
    <connection from=":A5_13" to="A5A6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A5_4" to="A5A6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A5_4" to="A5A6" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A5_6" to="A5A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A5_7" to="A5B5" fromLane="0" toLane="1" via=":A5_14_0" dir="t" state="m"/>
    <connection from=":A5_14" to="A5B5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A5_8" to="A5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A5_9" to="A5A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_9" to="A5A6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A5_11" to="A5A4" fromLane="0" toLane="1" via=":A5_15_0" dir="t" state="m"/>
    <connection from=":A5_15" to="A5A4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A6_0" to="A6A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_0" to="A6A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A6_2" to="A6B6" fromLane="0" toLane="1" via=":A6_12_0" dir="l" state="m"/>
    <connection from=":A6_12" to="A6B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A6_3" to="A6A7" fromLane="0" toLane="1" via=":A6_13_0" dir="t" state="m"/>
    <connection from=":A6_13" to="A6A7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A6_4" to="A6A7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_4" to="A6A7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A6_6" to="A6A5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A6_7" to="A6B6" fromLane="0" toLane="1" via=":A6_14_0" dir="t" state="m"/>
    <connection from=":A6_14" to="A6B6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A6_8" to="A6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_9" to="A6A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_9" to="A6A7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A6_11" to="A6A5" fromLane="0" toLane="1" via=":A6_15_0" dir="t" state="m"/>
    <connection from=":A6_15" to="A6A5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":A7_0" to="A7A6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A7_0" to="A7A6" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A7_2" to="A7B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A7_2" to="A7B7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="1" via=":B0_12_0" dir="t" state="m"/>
    <connection from=":B0_12" to="B0B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0C0" fromLane="0" toLane="1" via=":B0_13_0" dir="t" state="m"/>
    <connection from=":B0_13" to="B0C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_8" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_10" to="B0B1" fromLane="0" toLane="1" via=":B0_14_0" dir="l" state="m"/>
    <connection from=":B0_14" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_11" to="B0A0" fromLane="0" toLane="1" via=":B0_15_0" dir="t" state="m"/>
    <connection from=":B0_15" to="B0A0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_20_0" dir="l" state="m"/>
    <connection from=":B1_20" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" via=":B1_21_0" dir="t" state="m"/>
    <connection from=":B1_21" to="B1B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_6" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_8" to="B1B0" fromLane="0" toLane="1" via=":B1_22_0" dir="l" state="m"/>
    <connection from=":B1_22" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_9" to="B1C1" fromLane="0" toLane="1" via=":B1_23_0" dir="t" state="m"/>
    <connection from=":B1_23" to="B1C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_13" to="B1A1" fromLane="0" toLane="1" via=":B1_24_0" dir="l" state="m"/>
    <connection from=":B1_24" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_14" to="B1B0" fromLane="0" toLane="1" via=":B1_25_0" dir="t" state="m"/>
    <connection from=":B1_25" to="B1B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B1_15" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_16" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" via=":B1_26_0" dir="l" state="m"/>
    <connection from=":B1_26" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_19" to="B1A1" fromLane="0" toLane="1" via=":B1_27_0" dir="t" state="m"/>
    <connection from=":B1_27" to="B1A1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_20_0" dir="l" state="m"/>
    <connection from=":B2_20" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" via=":B2_21_0" dir="t" state="m"/>
    <connection from=":B2_21" to="B2B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_6" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="1" via=":B2_22_0" dir="l" state="m"/>
    <connection from=":B2_22" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_9" to="B2C2" fromLane="0" toLane="1" via=":B2_23_0" dir="t" state="m"/>
    <connection from=":B2_23" to="B2C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_13" to="B2A2" fromLane="0" toLane="1" via=":B2_24_0" dir="l" state="m"/>
    <connection from=":B2_24" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_14" to="B2B1" fromLane="0" toLane="1" via=":B2_25_0" dir="t" state="m"/>
    <connection from=":B2_25" to="B2B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_16" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_18" to="B2B3" fromLane="0" toLane="1" via=":B2_26_0" dir="l" state="m"/>
    <connection from=":B2_26" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_19" to="B2A2" fromLane="0" toLane="1" via=":B2_27_0" dir="t" state="m"/>
    <connection from=":B2_27" to="B2A2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_20_0" dir="l" state="m"/>
    <connection from=":B3_20" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="1" via=":B3_21_0" dir="t" state="m"/>
    <connection from=":B3_21" to="B3B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_5" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_6" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_6" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_8" to="B3B2" fromLane="0" toLane="1" via=":B3_22_0" dir="l" state="m"/>
    <connection from=":B3_22" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_9" to="B3C3" fromLane="0" toLane="1" via=":B3_23_0" dir="t" state="m"/>
    <connection from=":B3_23" to="B3C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_13" to="B3A3" fromLane="0" toLane="1" via=":B3_24_0" dir="l" state="m"/>
    <connection from=":B3_24" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_14" to="B3B2" fromLane="0" toLane="1" via=":B3_25_0" dir="t" state="m"/>
    <connection from=":B3_25" to="B3B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B3_15" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_16" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_18" to="B3B4" fromLane="0" toLane="1" via=":B3_26_0" dir="l" state="m"/>
    <connection from=":B3_26" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_19" to="B3A3" fromLane="0" toLane="1" via=":B3_27_0" dir="t" state="m"/>
    <connection from=":B3_27" to="B3A3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="1" via=":B4_20_0" dir="l" state="m"/>
    <connection from=":B4_20" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_4" to="B4B5" fromLane="0" toLane="1" via=":B4_21_0" dir="t" state="m"/>
    <connection from=":B4_21" to="B4B5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_5" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_6" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_6" to="B4A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_8" to="B4B3" fromLane="0" toLane="1" via=":B4_22_0" dir="l" state="m"/>
    <connection from=":B4_22" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_9" to="B4C4" fromLane="0" toLane="1" via=":B4_23_0" dir="t" state="m"/>
    <connection from=":B4_23" to="B4C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_10" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_11" to="B4B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_11" to="B4B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_13" to="B4A4" fromLane="0" toLane="1" via=":B4_24_0" dir="l" state="m"/>
    <connection from=":B4_24" to="B4A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_14" to="B4B3" fromLane="0" toLane="1" via=":B4_25_0" dir="t" state="m"/>
    <connection from=":B4_25" to="B4B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B4_15" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_16" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_16" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_18" to="B4B5" fromLane="0" toLane="1" via=":B4_26_0" dir="l" state="m"/>
    <connection from=":B4_26" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_19" to="B4A4" fromLane="0" toLane="1" via=":B4_27_0" dir="t" state="m"/>
    <connection from=":B4_27" to="B4A4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B5_0" to="B5A5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_3" to="B5C5" fromLane="0" toLane="1" via=":B5_20_0" dir="l" state="m"/>
    <connection from=":B5_20" to="B5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_4" to="B5B6" fromLane="0" toLane="1" via=":B5_21_0" dir="t" state="m"/>
    <connection from=":B5_21" to="B5B6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B5_5" to="B5B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_6" to="B5A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_6" to="B5A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_8" to="B5B4" fromLane="0" toLane="1" via=":B5_22_0" dir="l" state="m"/>
    <connection from=":B5_22" to="B5B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_9" to="B5C5" fromLane="0" toLane="1" via=":B5_23_0" dir="t" state="m"/>
    <connection from=":B5_23" to="B5C5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B5_10" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_11" to="B5B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_11" to="B5B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_13" to="B5A5" fromLane="0" toLane="1" via=":B5_24_0" dir="l" state="m"/>
    <connection from=":B5_24" to="B5A5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_14" to="B5B4" fromLane="0" toLane="1" via=":B5_25_0" dir="t" state="m"/>
    <connection from=":B5_25" to="B5B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B5_15" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_16" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_16" to="B5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_18" to="B5B6" fromLane="0" toLane="1" via=":B5_26_0" dir="l" state="m"/>
    <connection from=":B5_26" to="B5B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_19" to="B5A5" fromLane="0" toLane="1" via=":B5_27_0" dir="t" state="m"/>
    <connection from=":B5_27" to="B5A5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B6_0" to="B6A6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_1" to="B6B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_3" to="B6C6" fromLane="0" toLane="1" via=":B6_20_0" dir="l" state="m"/>
    <connection from=":B6_20" to="B6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_4" to="B6B7" fromLane="0" toLane="1" via=":B6_21_0" dir="t" state="m"/>
    <connection from=":B6_21" to="B6B7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B6_5" to="B6B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_6" to="B6A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_6" to="B6A6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_8" to="B6B5" fromLane="0" toLane="1" via=":B6_22_0" dir="l" state="m"/>
    <connection from=":B6_22" to="B6B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_9" to="B6C6" fromLane="0" toLane="1" via=":B6_23_0" dir="t" state="m"/>
    <connection from=":B6_23" to="B6C6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B6_10" to="B6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_11" to="B6B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_11" to="B6B7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_13" to="B6A6" fromLane="0" toLane="1" via=":B6_24_0" dir="l" state="m"/>
    <connection from=":B6_24" to="B6A6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_14" to="B6B5" fromLane="0" toLane="1" via=":B6_25_0" dir="t" state="m"/>
    <connection from=":B6_25" to="B6B5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B6_15" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_16" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_16" to="B6C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_18" to="B6B7" fromLane="0" toLane="1" via=":B6_26_0" dir="l" state="m"/>
    <connection from=":B6_26" to="B6B7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_19" to="B6A6" fromLane="0" toLane="1" via=":B6_27_0" dir="t" state="m"/>
    <connection from=":B6_27" to="B6A6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B7_0" to="B7A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_0" to="B7A7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B7_2" to="B7B6" fromLane="0" toLane="1" via=":B7_12_0" dir="l" state="m"/>
    <connection from=":B7_12" to="B7B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B7_3" to="B7C7" fromLane="0" toLane="1" via=":B7_13_0" dir="t" state="m"/>
    <connection from=":B7_13" to="B7C7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B7_4" to="B7C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_4" to="B7C7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B7_6" to="B7A7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B7_7" to="B7B6" fromLane="0" toLane="1" via=":B7_14_0" dir="t" state="m"/>
    <connection from=":B7_14" to="B7B6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":B7_8" to="B7B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_9" to="B7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_9" to="B7C7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B7_11" to="B7A7" fromLane="0" toLane="1" via=":B7_15_0" dir="t" state="m"/>
    <connection from=":B7_15" to="B7A7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_3" to="C0C1" fromLane="0" toLane="1" via=":C0_12_0" dir="t" state="m"/>
    <connection from=":C0_12" to="C0C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_7" to="C0D0" fromLane="0" toLane="1" via=":C0_13_0" dir="t" state="m"/>
    <connection from=":C0_13" to="C0D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C0_8" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_8" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_10" to="C0C1" fromLane="0" toLane="1" via=":C0_14_0" dir="l" state="m"/>
    <connection from=":C0_14" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_11" to="C0B0" fromLane="0" toLane="1" via=":C0_15_0" dir="t" state="m"/>
    <connection from=":C0_15" to="C0B0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_20_0" dir="l" state="m"/>
    <connection from=":C1_20" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="1" via=":C1_21_0" dir="t" state="m"/>
    <connection from=":C1_21" to="C1C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_8" to="C1C0" fromLane="0" toLane="1" via=":C1_22_0" dir="l" state="m"/>
    <connection from=":C1_22" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_9" to="C1D1" fromLane="0" toLane="1" via=":C1_23_0" dir="t" state="m"/>
    <connection from=":C1_23" to="C1D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_13" to="C1B1" fromLane="0" toLane="1" via=":C1_24_0" dir="l" state="m"/>
    <connection from=":C1_24" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_14" to="C1C0" fromLane="0" toLane="1" via=":C1_25_0" dir="t" state="m"/>
    <connection from=":C1_25" to="C1C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C1_15" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_16" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_18" to="C1C2" fromLane="0" toLane="1" via=":C1_26_0" dir="l" state="m"/>
    <connection from=":C1_26" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_19" to="C1B1" fromLane="0" toLane="1" via=":C1_27_0" dir="t" state="m"/>
    <connection from=":C1_27" to="C1B1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_20_0" dir="l" state="m"/>
    <connection from=":C2_20" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="1" via=":C2_21_0" dir="t" state="m"/>
    <connection from=":C2_21" to="C2C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="1" via=":C2_22_0" dir="l" state="m"/>
    <connection from=":C2_22" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_9" to="C2D2" fromLane="0" toLane="1" via=":C2_23_0" dir="t" state="m"/>
    <connection from=":C2_23" to="C2D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_13" to="C2B2" fromLane="0" toLane="1" via=":C2_24_0" dir="l" state="m"/>
    <connection from=":C2_24" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_14" to="C2C1" fromLane="0" toLane="1" via=":C2_25_0" dir="t" state="m"/>
    <connection from=":C2_25" to="C2C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C2_15" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_16" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_18" to="C2C3" fromLane="0" toLane="1" via=":C2_26_0" dir="l" state="m"/>
    <connection from=":C2_26" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_19" to="C2B2" fromLane="0" toLane="1" via=":C2_27_0" dir="t" state="m"/>
    <connection from=":C2_27" to="C2B2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="1" via=":C3_20_0" dir="l" state="m"/>
    <connection from=":C3_20" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="1" via=":C3_21_0" dir="t" state="m"/>
    <connection from=":C3_21" to="C3C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_5" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_6" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_6" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="0" toLane="1" via=":C3_22_0" dir="l" state="m"/>
    <connection from=":C3_22" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_9" to="C3D3" fromLane="0" toLane="1" via=":C3_23_0" dir="t" state="m"/>
    <connection from=":C3_23" to="C3D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_13" to="C3B3" fromLane="0" toLane="1" via=":C3_24_0" dir="l" state="m"/>
    <connection from=":C3_24" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_14" to="C3C2" fromLane="0" toLane="1" via=":C3_25_0" dir="t" state="m"/>
    <connection from=":C3_25" to="C3C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C3_15" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_16" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_18" to="C3C4" fromLane="0" toLane="1" via=":C3_26_0" dir="l" state="m"/>
    <connection from=":C3_26" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_19" to="C3B3" fromLane="0" toLane="1" via=":C3_27_0" dir="t" state="m"/>
    <connection from=":C3_27" to="C3B3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="0" toLane="1" via=":C4_20_0" dir="l" state="m"/>
    <connection from=":C4_20" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_4" to="C4C5" fromLane="0" toLane="1" via=":C4_21_0" dir="t" state="m"/>
    <connection from=":C4_21" to="C4C5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_5" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_6" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_6" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_8" to="C4C3" fromLane="0" toLane="1" via=":C4_22_0" dir="l" state="m"/>
    <connection from=":C4_22" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_9" to="C4D4" fromLane="0" toLane="1" via=":C4_23_0" dir="t" state="m"/>
    <connection from=":C4_23" to="C4D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_10" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_11" to="C4C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_11" to="C4C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_13" to="C4B4" fromLane="0" toLane="1" via=":C4_24_0" dir="l" state="m"/>
    <connection from=":C4_24" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_14" to="C4C3" fromLane="0" toLane="1" via=":C4_25_0" dir="t" state="m"/>
    <connection from=":C4_25" to="C4C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C4_15" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_16" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_16" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_18" to="C4C5" fromLane="0" toLane="1" via=":C4_26_0" dir="l" state="m"/>
    <connection from=":C4_26" to="C4C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_19" to="C4B4" fromLane="0" toLane="1" via=":C4_27_0" dir="t" state="m"/>
    <connection from=":C4_27" to="C4B4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_3" to="C5D5" fromLane="0" toLane="1" via=":C5_20_0" dir="l" state="m"/>
    <connection from=":C5_20" to="C5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_4" to="C5C6" fromLane="0" toLane="1" via=":C5_21_0" dir="t" state="m"/>
    <connection from=":C5_21" to="C5C6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C5_5" to="C5C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_6" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_6" to="C5B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_8" to="C5C4" fromLane="0" toLane="1" via=":C5_22_0" dir="l" state="m"/>
    <connection from=":C5_22" to="C5C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_9" to="C5D5" fromLane="0" toLane="1" via=":C5_23_0" dir="t" state="m"/>
    <connection from=":C5_23" to="C5D5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C5_10" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_11" to="C5C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_11" to="C5C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_13" to="C5B5" fromLane="0" toLane="1" via=":C5_24_0" dir="l" state="m"/>
    <connection from=":C5_24" to="C5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_14" to="C5C4" fromLane="0" toLane="1" via=":C5_25_0" dir="t" state="m"/>
    <connection from=":C5_25" to="C5C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C5_15" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_16" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_16" to="C5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_18" to="C5C6" fromLane="0" toLane="1" via=":C5_26_0" dir="l" state="m"/>
    <connection from=":C5_26" to="C5C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_19" to="C5B5" fromLane="0" toLane="1" via=":C5_27_0" dir="t" state="m"/>
    <connection from=":C5_27" to="C5B5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C6_0" to="C6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_1" to="C6C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_3" to="C6D6" fromLane="0" toLane="1" via=":C6_20_0" dir="l" state="m"/>
    <connection from=":C6_20" to="C6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_4" to="C6C7" fromLane="0" toLane="1" via=":C6_21_0" dir="t" state="m"/>
    <connection from=":C6_21" to="C6C7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C6_5" to="C6C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_6" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_6" to="C6B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_8" to="C6C5" fromLane="0" toLane="1" via=":C6_22_0" dir="l" state="m"/>
    <connection from=":C6_22" to="C6C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_9" to="C6D6" fromLane="0" toLane="1" via=":C6_23_0" dir="t" state="m"/>
    <connection from=":C6_23" to="C6D6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C6_10" to="C6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_11" to="C6C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_11" to="C6C7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_13" to="C6B6" fromLane="0" toLane="1" via=":C6_24_0" dir="l" state="m"/>
    <connection from=":C6_24" to="C6B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_14" to="C6C5" fromLane="0" toLane="1" via=":C6_25_0" dir="t" state="m"/>
    <connection from=":C6_25" to="C6C5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C6_15" to="C6C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_16" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_16" to="C6D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_18" to="C6C7" fromLane="0" toLane="1" via=":C6_26_0" dir="l" state="m"/>
    <connection from=":C6_26" to="C6C7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_19" to="C6B6" fromLane="0" toLane="1" via=":C6_27_0" dir="t" state="m"/>
    <connection from=":C6_27" to="C6B6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C7_0" to="C7B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_0" to="C7B7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_2" to="C7C6" fromLane="0" toLane="1" via=":C7_12_0" dir="l" state="m"/>
    <connection from=":C7_12" to="C7C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C7_3" to="C7D7" fromLane="0" toLane="1" via=":C7_13_0" dir="t" state="m"/>
    <connection from=":C7_13" to="C7D7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C7_4" to="C7D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_4" to="C7D7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C7_6" to="C7B7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C7_7" to="C7C6" fromLane="0" toLane="1" via=":C7_14_0" dir="t" state="m"/>
    <connection from=":C7_14" to="C7C6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":C7_8" to="C7C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_9" to="C7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_9" to="C7D7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_11" to="C7B7" fromLane="0" toLane="1" via=":C7_15_0" dir="t" state="m"/>
    <connection from=":C7_15" to="C7B7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D0_2" to="D0E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_3" to="D0D1" fromLane="0" toLane="1" via=":D0_12_0" dir="t" state="m"/>
    <connection from=":D0_12" to="D0D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_7" to="D0E0" fromLane="0" toLane="1" via=":D0_13_0" dir="t" state="m"/>
    <connection from=":D0_13" to="D0E0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D0_8" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_8" to="D0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_10" to="D0D1" fromLane="0" toLane="1" via=":D0_14_0" dir="l" state="m"/>
    <connection from=":D0_14" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_11" to="D0C0" fromLane="0" toLane="1" via=":D0_15_0" dir="t" state="m"/>
    <connection from=":D0_15" to="D0C0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="1" via=":D1_20_0" dir="l" state="m"/>
    <connection from=":D1_20" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="1" via=":D1_21_0" dir="t" state="m"/>
    <connection from=":D1_21" to="D1D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_6" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_6" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_8" to="D1D0" fromLane="0" toLane="1" via=":D1_22_0" dir="l" state="m"/>
    <connection from=":D1_22" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_9" to="D1E1" fromLane="0" toLane="1" via=":D1_23_0" dir="t" state="m"/>
    <connection from=":D1_23" to="D1E1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_10" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_13" to="D1C1" fromLane="0" toLane="1" via=":D1_24_0" dir="l" state="m"/>
    <connection from=":D1_24" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_14" to="D1D0" fromLane="0" toLane="1" via=":D1_25_0" dir="t" state="m"/>
    <connection from=":D1_25" to="D1D0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D1_15" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_16" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_16" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_18" to="D1D2" fromLane="0" toLane="1" via=":D1_26_0" dir="l" state="m"/>
    <connection from=":D1_26" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_19" to="D1C1" fromLane="0" toLane="1" via=":D1_27_0" dir="t" state="m"/>
    <connection from=":D1_27" to="D1C1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="1" via=":D2_20_0" dir="l" state="m"/>
    <connection from=":D2_20" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="1" via=":D2_21_0" dir="t" state="m"/>
    <connection from=":D2_21" to="D2D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_5" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_6" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_6" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_8" to="D2D1" fromLane="0" toLane="1" via=":D2_22_0" dir="l" state="m"/>
    <connection from=":D2_22" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_9" to="D2E2" fromLane="0" toLane="1" via=":D2_23_0" dir="t" state="m"/>
    <connection from=":D2_23" to="D2E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_10" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_13" to="D2C2" fromLane="0" toLane="1" via=":D2_24_0" dir="l" state="m"/>
    <connection from=":D2_24" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_14" to="D2D1" fromLane="0" toLane="1" via=":D2_25_0" dir="t" state="m"/>
    <connection from=":D2_25" to="D2D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D2_15" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_16" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_16" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_18" to="D2D3" fromLane="0" toLane="1" via=":D2_26_0" dir="l" state="m"/>
    <connection from=":D2_26" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_19" to="D2C2" fromLane="0" toLane="1" via=":D2_27_0" dir="t" state="m"/>
    <connection from=":D2_27" to="D2C2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="1" via=":D3_20_0" dir="l" state="m"/>
    <connection from=":D3_20" to="D3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="1" via=":D3_21_0" dir="t" state="m"/>
    <connection from=":D3_21" to="D3D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_5" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_6" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_6" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_8" to="D3D2" fromLane="0" toLane="1" via=":D3_22_0" dir="l" state="m"/>
    <connection from=":D3_22" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_9" to="D3E3" fromLane="0" toLane="1" via=":D3_23_0" dir="t" state="m"/>
    <connection from=":D3_23" to="D3E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_10" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_11" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_11" to="D3D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_13" to="D3C3" fromLane="0" toLane="1" via=":D3_24_0" dir="l" state="m"/>
    <connection from=":D3_24" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_14" to="D3D2" fromLane="0" toLane="1" via=":D3_25_0" dir="t" state="m"/>
    <connection from=":D3_25" to="D3D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D3_15" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_16" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_16" to="D3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_18" to="D3D4" fromLane="0" toLane="1" via=":D3_26_0" dir="l" state="m"/>
    <connection from=":D3_26" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_19" to="D3C3" fromLane="0" toLane="1" via=":D3_27_0" dir="t" state="m"/>
    <connection from=":D3_27" to="D3C3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="1" via=":D4_20_0" dir="l" state="m"/>
    <connection from=":D4_20" to="D4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_4" to="D4D5" fromLane="0" toLane="1" via=":D4_21_0" dir="t" state="m"/>
    <connection from=":D4_21" to="D4D5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_5" to="D4D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_6" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_6" to="D4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_8" to="D4D3" fromLane="0" toLane="1" via=":D4_22_0" dir="l" state="m"/>
    <connection from=":D4_22" to="D4D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_9" to="D4E4" fromLane="0" toLane="1" via=":D4_23_0" dir="t" state="m"/>
    <connection from=":D4_23" to="D4E4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_10" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_11" to="D4D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_11" to="D4D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_13" to="D4C4" fromLane="0" toLane="1" via=":D4_24_0" dir="l" state="m"/>
    <connection from=":D4_24" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_14" to="D4D3" fromLane="0" toLane="1" via=":D4_25_0" dir="t" state="m"/>
    <connection from=":D4_25" to="D4D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D4_15" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_16" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_16" to="D4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_18" to="D4D5" fromLane="0" toLane="1" via=":D4_26_0" dir="l" state="m"/>
    <connection from=":D4_26" to="D4D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_19" to="D4C4" fromLane="0" toLane="1" via=":D4_27_0" dir="t" state="m"/>
    <connection from=":D4_27" to="D4C4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D5_0" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_3" to="D5E5" fromLane="0" toLane="1" via=":D5_20_0" dir="l" state="m"/>
    <connection from=":D5_20" to="D5E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_4" to="D5D6" fromLane="0" toLane="1" via=":D5_21_0" dir="t" state="m"/>
    <connection from=":D5_21" to="D5D6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D5_5" to="D5D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_6" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_6" to="D5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_8" to="D5D4" fromLane="0" toLane="1" via=":D5_22_0" dir="l" state="m"/>
    <connection from=":D5_22" to="D5D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_9" to="D5E5" fromLane="0" toLane="1" via=":D5_23_0" dir="t" state="m"/>
    <connection from=":D5_23" to="D5E5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D5_10" to="D5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_11" to="D5D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_11" to="D5D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_13" to="D5C5" fromLane="0" toLane="1" via=":D5_24_0" dir="l" state="m"/>
    <connection from=":D5_24" to="D5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_14" to="D5D4" fromLane="0" toLane="1" via=":D5_25_0" dir="t" state="m"/>
    <connection from=":D5_25" to="D5D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D5_15" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_16" to="D5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_16" to="D5E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_18" to="D5D6" fromLane="0" toLane="1" via=":D5_26_0" dir="l" state="m"/>
    <connection from=":D5_26" to="D5D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_19" to="D5C5" fromLane="0" toLane="1" via=":D5_27_0" dir="t" state="m"/>
    <connection from=":D5_27" to="D5C5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D6_0" to="D6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_1" to="D6D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_3" to="D6E6" fromLane="0" toLane="1" via=":D6_20_0" dir="l" state="m"/>
    <connection from=":D6_20" to="D6E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_4" to="D6D7" fromLane="0" toLane="1" via=":D6_21_0" dir="t" state="m"/>
    <connection from=":D6_21" to="D6D7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D6_5" to="D6D7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_6" to="D6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_6" to="D6C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_8" to="D6D5" fromLane="0" toLane="1" via=":D6_22_0" dir="l" state="m"/>
    <connection from=":D6_22" to="D6D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_9" to="D6E6" fromLane="0" toLane="1" via=":D6_23_0" dir="t" state="m"/>
    <connection from=":D6_23" to="D6E6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D6_10" to="D6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_11" to="D6D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_11" to="D6D7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_13" to="D6C6" fromLane="0" toLane="1" via=":D6_24_0" dir="l" state="m"/>
    <connection from=":D6_24" to="D6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_14" to="D6D5" fromLane="0" toLane="1" via=":D6_25_0" dir="t" state="m"/>
    <connection from=":D6_25" to="D6D5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D6_15" to="D6D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_16" to="D6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_16" to="D6E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_18" to="D6D7" fromLane="0" toLane="1" via=":D6_26_0" dir="l" state="m"/>
    <connection from=":D6_26" to="D6D7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_19" to="D6C6" fromLane="0" toLane="1" via=":D6_27_0" dir="t" state="m"/>
    <connection from=":D6_27" to="D6C6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D7_0" to="D7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_0" to="D7C7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D7_2" to="D7D6" fromLane="0" toLane="1" via=":D7_12_0" dir="l" state="m"/>
    <connection from=":D7_12" to="D7D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D7_3" to="D7E7" fromLane="0" toLane="1" via=":D7_13_0" dir="t" state="m"/>
    <connection from=":D7_13" to="D7E7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D7_4" to="D7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_4" to="D7E7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D7_6" to="D7C7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D7_7" to="D7D6" fromLane="0" toLane="1" via=":D7_14_0" dir="t" state="m"/>
    <connection from=":D7_14" to="D7D6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":D7_8" to="D7D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_9" to="D7E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_9" to="D7E7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D7_11" to="D7C7" fromLane="0" toLane="1" via=":D7_15_0" dir="t" state="m"/>
    <connection from=":D7_15" to="D7C7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E0_2" to="E0E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_2" to="E0E1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1E2" fromLane="0" toLane="1" via=":E1_12_0" dir="t" state="m"/>
    <connection from=":E1_12" to="E1E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_6" to="E1D1" fromLane="0" toLane="1" via=":E1_13_0" dir="l" state="m"/>
    <connection from=":E1_13" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_7" to="E1E0" fromLane="0" toLane="1" via=":E1_14_0" dir="t" state="m"/>
    <connection from=":E1_14" to="E1E0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E1_8" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_8" to="E1E0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E1_10" to="E1E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_11" to="E1D1" fromLane="0" toLane="1" via=":E1_15_0" dir="t" state="m"/>
    <connection from=":E1_15" to="E1D1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2E3" fromLane="0" toLane="1" via=":E2_12_0" dir="t" state="m"/>
    <connection from=":E2_12" to="E2E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_4" to="E2E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_6" to="E2D2" fromLane="0" toLane="1" via=":E2_13_0" dir="l" state="m"/>
    <connection from=":E2_13" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_7" to="E2E1" fromLane="0" toLane="1" via=":E2_14_0" dir="t" state="m"/>
    <connection from=":E2_14" to="E2E1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E2_8" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_8" to="E2E1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E2_10" to="E2E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_11" to="E2D2" fromLane="0" toLane="1" via=":E2_15_0" dir="t" state="m"/>
    <connection from=":E2_15" to="E2D2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_3" to="E3E4" fromLane="0" toLane="1" via=":E3_12_0" dir="t" state="m"/>
    <connection from=":E3_12" to="E3E4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_6" to="E3D3" fromLane="0" toLane="1" via=":E3_13_0" dir="l" state="m"/>
    <connection from=":E3_13" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_7" to="E3E2" fromLane="0" toLane="1" via=":E3_14_0" dir="t" state="m"/>
    <connection from=":E3_14" to="E3E2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E3_8" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_8" to="E3E2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E3_10" to="E3E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_11" to="E3D3" fromLane="0" toLane="1" via=":E3_15_0" dir="t" state="m"/>
    <connection from=":E3_15" to="E3D3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_3" to="E4E5" fromLane="0" toLane="1" via=":E4_12_0" dir="t" state="m"/>
    <connection from=":E4_12" to="E4E5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4_4" to="E4E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_4" to="E4E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_6" to="E4D4" fromLane="0" toLane="1" via=":E4_13_0" dir="l" state="m"/>
    <connection from=":E4_13" to="E4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_7" to="E4E3" fromLane="0" toLane="1" via=":E4_14_0" dir="t" state="m"/>
    <connection from=":E4_14" to="E4E3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E4_8" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_8" to="E4E3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E4_10" to="E4E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_11" to="E4D4" fromLane="0" toLane="1" via=":E4_15_0" dir="t" state="m"/>
    <connection from=":E4_15" to="E4D4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E5_0" to="E5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_1" to="E5E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_1" to="E5E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_3" to="E5E6" fromLane="0" toLane="1" via=":E5_12_0" dir="t" state="m"/>
    <connection from=":E5_12" to="E5E6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E5_4" to="E5E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_4" to="E5E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_6" to="E5D5" fromLane="0" toLane="1" via=":E5_13_0" dir="l" state="m"/>
    <connection from=":E5_13" to="E5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_7" to="E5E4" fromLane="0" toLane="1" via=":E5_14_0" dir="t" state="m"/>
    <connection from=":E5_14" to="E5E4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E5_8" to="E5E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_8" to="E5E4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E5_10" to="E5E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_11" to="E5D5" fromLane="0" toLane="1" via=":E5_15_0" dir="t" state="m"/>
    <connection from=":E5_15" to="E5D5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E6_0" to="E6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_1" to="E6E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_1" to="E6E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E6_3" to="E6E7" fromLane="0" toLane="1" via=":E6_12_0" dir="t" state="m"/>
    <connection from=":E6_12" to="E6E7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E6_4" to="E6E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_4" to="E6E7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E6_6" to="E6D6" fromLane="0" toLane="1" via=":E6_13_0" dir="l" state="m"/>
    <connection from=":E6_13" to="E6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_7" to="E6E5" fromLane="0" toLane="1" via=":E6_14_0" dir="t" state="m"/>
    <connection from=":E6_14" to="E6E5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E6_8" to="E6E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_8" to="E6E5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E6_10" to="E6E7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_11" to="E6D6" fromLane="0" toLane="1" via=":E6_15_0" dir="t" state="m"/>
    <connection from=":E6_15" to="E6D6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":E7_0" to="E7D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_0" to="E7D7" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":E7_2" to="E7E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_2" to="E7E6" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
