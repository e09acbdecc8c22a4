<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T21:06:22.243012+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="grid-plain.nod.xml"/>
        <edge-files value="grid-one-way.edg.xml"/>
    </input>

    <output>
        <output-file value="grid.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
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
        <lane id=":A1_0_0" index="0" speed="13.89" length="14.40" shape="-4.80,90.40 -4.80,76.00"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="14.40" shape="-1.60,90.40 -1.60,76.00"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="6.51" length="9.03" shape="10.40,84.80 7.95,85.15 6.20,86.20 5.15,87.95 4.80,90.40"/>
        <lane id=":A1_2_1" index="1" speed="8.00" length="14.19" shape="10.40,81.60 6.55,82.15 3.80,83.80 2.15,86.55 1.60,90.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="8.10" length="14.57" shape="10.40,81.60 5.15,81.25 1.40,80.20 -0.85,78.45 -1.60,76.00"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="14.40" shape="4.80,76.00 4.80,90.40"/>
        <lane id=":A1_5_1" index="1" speed="13.89" length="14.40" shape="1.60,76.00 1.60,90.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="13.89" length="14.40" shape="-4.80,164.00 -4.80,149.60"/>
        <lane id=":A2_0_1" index="1" speed="13.89" length="14.40" shape="-1.60,164.00 -1.60,149.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="8.10" length="2.37" shape="-1.60,164.00 -0.91,161.73"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="8.10" length="12.20" shape="-0.91,161.73 -0.85,161.55 1.40,159.80 5.15,158.75 10.40,158.40"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="6.51" length="9.03" shape="4.80,149.60 5.15,152.05 6.20,153.80 7.95,154.85 10.40,155.20"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="13.89" length="14.40" shape="4.80,149.60 4.80,164.00"/>
        <lane id=":A2_4_1" index="1" speed="13.89" length="14.40" shape="1.60,149.60 1.60,164.00"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="13.89" length="14.40" shape="-4.80,250.40 -4.80,236.00"/>
        <lane id=":A3_0_1" index="1" speed="13.89" length="14.40" shape="-1.60,250.40 -1.60,236.00"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="6.51" length="9.03" shape="10.40,244.80 7.95,245.15 6.20,246.20 5.15,247.95 4.80,250.40"/>
        <lane id=":A3_2_1" index="1" speed="8.00" length="14.19" shape="10.40,241.60 6.55,242.15 3.80,243.80 2.15,246.55 1.60,250.40"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="8.10" length="14.57" shape="10.40,241.60 5.15,241.25 1.40,240.20 -0.85,238.45 -1.60,236.00"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="13.89" length="14.40" shape="4.80,236.00 4.80,250.40"/>
        <lane id=":A3_5_1" index="1" speed="13.89" length="14.40" shape="1.60,236.00 1.60,250.40"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="13.89" length="14.40" shape="-4.80,324.00 -4.80,309.60"/>
        <lane id=":A4_0_1" index="1" speed="13.89" length="14.40" shape="-1.60,324.00 -1.60,309.60"/>
    </edge>
    <edge id=":A4_2" function="internal">
        <lane id=":A4_2_0" index="0" speed="8.10" length="2.37" shape="-1.60,324.00 -0.91,321.73"/>
    </edge>
    <edge id=":A4_6" function="internal">
        <lane id=":A4_6_0" index="0" speed="8.10" length="12.20" shape="-0.91,321.73 -0.85,321.55 1.40,319.80 5.15,318.75 10.40,318.40"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="6.51" length="9.03" shape="4.80,309.60 5.15,312.05 6.20,313.80 7.95,314.85 10.40,315.20"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" speed="13.89" length="14.40" shape="4.80,309.60 4.80,324.00"/>
        <lane id=":A4_4_1" index="1" speed="13.89" length="14.40" shape="1.60,309.60 1.60,324.00"/>
    </edge>
    <edge id=":A5_0" function="internal">
        <lane id=":A5_0_0" index="0" speed="13.89" length="14.40" shape="-4.80,410.40 -4.80,396.00"/>
        <lane id=":A5_0_1" index="1" speed="13.89" length="14.40" shape="-1.60,410.40 -1.60,396.00"/>
    </edge>
    <edge id=":A5_2" function="internal">
        <lane id=":A5_2_0" index="0" speed="6.51" length="9.03" shape="10.40,404.80 7.95,405.15 6.20,406.20 5.15,407.95 4.80,410.40"/>
        <lane id=":A5_2_1" index="1" speed="8.00" length="14.19" shape="10.40,401.60 6.55,402.15 3.80,403.80 2.15,406.55 1.60,410.40"/>
    </edge>
    <edge id=":A5_4" function="internal">
        <lane id=":A5_4_0" index="0" speed="8.10" length="14.57" shape="10.40,401.60 5.15,401.25 1.40,400.20 -0.85,398.45 -1.60,396.00"/>
    </edge>
    <edge id=":A5_5" function="internal">
        <lane id=":A5_5_0" index="0" speed="13.89" length="14.40" shape="4.80,396.00 4.80,410.40"/>
        <lane id=":A5_5_1" index="1" speed="13.89" length="14.40" shape="1.60,396.00 1.60,410.40"/>
    </edge>
    <edge id=":A6_0" function="internal">
        <lane id=":A6_0_0" index="0" speed="13.89" length="14.40" shape="-4.80,484.00 -4.80,469.60"/>
        <lane id=":A6_0_1" index="1" speed="13.89" length="14.40" shape="-1.60,484.00 -1.60,469.60"/>
    </edge>
    <edge id=":A6_2" function="internal">
        <lane id=":A6_2_0" index="0" speed="8.10" length="2.37" shape="-1.60,484.00 -0.91,481.73"/>
    </edge>
    <edge id=":A6_6" function="internal">
        <lane id=":A6_6_0" index="0" speed="8.10" length="12.20" shape="-0.91,481.73 -0.85,481.55 1.40,479.80 5.15,478.75 10.40,478.40"/>
    </edge>
    <edge id=":A6_3" function="internal">
        <lane id=":A6_3_0" index="0" speed="6.51" length="9.03" shape="4.80,469.60 5.15,472.05 6.20,473.80 7.95,474.85 10.40,475.20"/>
    </edge>
    <edge id=":A6_4" function="internal">
        <lane id=":A6_4_0" index="0" speed="13.89" length="14.40" shape="4.80,469.60 4.80,484.00"/>
        <lane id=":A6_4_1" index="1" speed="13.89" length="14.40" shape="1.60,469.60 1.60,484.00"/>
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
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="280.40,4.80 277.95,5.15 276.20,6.20 275.15,7.95 274.80,10.40"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="14.40" shape="280.40,4.80 266.00,4.80"/>
        <lane id=":B0_1_1" index="1" speed="13.89" length="14.40" shape="280.40,1.60 266.00,1.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="13.89" length="14.40" shape="266.00,-4.80 280.40,-4.80"/>
        <lane id=":B0_3_1" index="1" speed="13.89" length="14.40" shape="266.00,-1.60 280.40,-1.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="8.10" length="2.37" shape="266.00,-1.60 268.27,-0.91"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="8.10" length="12.20" shape="268.27,-0.91 268.45,-0.85 270.20,1.40 271.25,5.15 271.60,10.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="280.40,84.80 277.95,85.15 276.20,86.20 275.15,87.95 274.80,90.40"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="14.40" shape="280.40,84.80 266.00,84.80"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="14.40" shape="280.40,81.60 266.00,81.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="13.89" length="14.40" shape="274.80,76.00 274.80,90.40"/>
        <lane id=":B1_3_1" index="1" speed="13.89" length="14.40" shape="271.60,76.00 271.60,90.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="6.51" length="9.03" shape="271.60,76.00 271.25,78.45 270.20,80.20 268.45,81.25 266.00,81.60"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="274.80,149.60 275.15,152.05 276.20,153.80 277.95,154.85 280.40,155.20"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="14.40" shape="274.80,149.60 274.80,164.00"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="14.40" shape="271.60,149.60 271.60,164.00"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="13.89" length="14.40" shape="266.00,155.20 280.40,155.20"/>
        <lane id=":B2_3_1" index="1" speed="13.89" length="14.40" shape="266.00,158.40 280.40,158.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="6.51" length="9.03" shape="266.00,158.40 268.45,158.75 270.20,159.80 271.25,161.55 271.60,164.00"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="280.40,244.80 277.95,245.15 276.20,246.20 275.15,247.95 274.80,250.40"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="14.40" shape="280.40,244.80 266.00,244.80"/>
        <lane id=":B3_1_1" index="1" speed="13.89" length="14.40" shape="280.40,241.60 266.00,241.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="13.89" length="14.40" shape="274.80,236.00 274.80,250.40"/>
        <lane id=":B3_3_1" index="1" speed="13.89" length="14.40" shape="271.60,236.00 271.60,250.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="6.51" length="9.03" shape="271.60,236.00 271.25,238.45 270.20,240.20 268.45,241.25 266.00,241.60"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.51" length="9.03" shape="274.80,309.60 275.15,312.05 276.20,313.80 277.95,314.85 280.40,315.20"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="14.40" shape="274.80,309.60 274.80,324.00"/>
        <lane id=":B4_1_1" index="1" speed="13.89" length="14.40" shape="271.60,309.60 271.60,324.00"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="13.89" length="14.40" shape="266.00,315.20 280.40,315.20"/>
        <lane id=":B4_3_1" index="1" speed="13.89" length="14.40" shape="266.00,318.40 280.40,318.40"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="6.51" length="9.03" shape="266.00,318.40 268.45,318.75 270.20,319.80 271.25,321.55 271.60,324.00"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="6.51" length="9.03" shape="280.40,404.80 277.95,405.15 276.20,406.20 275.15,407.95 274.80,410.40"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="13.89" length="14.40" shape="280.40,404.80 266.00,404.80"/>
        <lane id=":B5_1_1" index="1" speed="13.89" length="14.40" shape="280.40,401.60 266.00,401.60"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="13.89" length="14.40" shape="274.80,396.00 274.80,410.40"/>
        <lane id=":B5_3_1" index="1" speed="13.89" length="14.40" shape="271.60,396.00 271.60,410.40"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="6.51" length="9.03" shape="271.60,396.00 271.25,398.45 270.20,400.20 268.45,401.25 266.00,401.60"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="6.51" length="9.03" shape="274.80,469.60 275.15,472.05 276.20,473.80 277.95,474.85 280.40,475.20"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="13.89" length="14.40" shape="274.80,469.60 274.80,484.00"/>
        <lane id=":B6_1_1" index="1" speed="13.89" length="14.40" shape="271.60,469.60 271.60,484.00"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="13.89" length="14.40" shape="266.00,475.20 280.40,475.20"/>
        <lane id=":B6_3_1" index="1" speed="13.89" length="14.40" shape="266.00,478.40 280.40,478.40"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" speed="6.51" length="9.03" shape="266.00,478.40 268.45,478.75 270.20,479.80 271.25,481.55 271.60,484.00"/>
    </edge>
    <edge id=":B7_0" function="internal">
        <lane id=":B7_0_0" index="0" speed="13.89" length="14.40" shape="280.40,564.80 266.00,564.80"/>
        <lane id=":B7_0_1" index="1" speed="13.89" length="14.40" shape="280.40,561.60 266.00,561.60"/>
    </edge>
    <edge id=":B7_2" function="internal">
        <lane id=":B7_2_0" index="0" speed="6.51" length="9.03" shape="274.80,549.60 275.15,552.05 276.20,553.80 277.95,554.85 280.40,555.20"/>
        <lane id=":B7_2_1" index="1" speed="8.00" length="14.19" shape="271.60,549.60 272.15,553.45 273.80,556.20 276.55,557.85 280.40,558.40"/>
    </edge>
    <edge id=":B7_4" function="internal">
        <lane id=":B7_4_0" index="0" speed="8.10" length="14.57" shape="271.60,549.60 271.25,554.85 270.20,558.60 268.45,560.85 266.00,561.60"/>
    </edge>
    <edge id=":B7_5" function="internal">
        <lane id=":B7_5_0" index="0" speed="13.89" length="14.40" shape="266.00,555.20 280.40,555.20"/>
        <lane id=":B7_5_1" index="1" speed="13.89" length="14.40" shape="266.00,558.40 280.40,558.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="535.20,10.40 534.85,7.95 533.80,6.20 532.05,5.15 529.60,4.80"/>
        <lane id=":C0_0_1" index="1" speed="8.00" length="14.19" shape="538.40,10.40 537.85,6.55 536.20,3.80 533.45,2.15 529.60,1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="8.10" length="14.57" shape="538.40,10.40 538.75,5.15 539.80,1.40 541.55,-0.85 544.00,-1.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="13.89" length="14.40" shape="544.00,4.80 529.60,4.80"/>
        <lane id=":C0_3_1" index="1" speed="13.89" length="14.40" shape="544.00,1.60 529.60,1.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="13.89" length="14.40" shape="529.60,-4.80 544.00,-4.80"/>
        <lane id=":C0_5_1" index="1" speed="13.89" length="14.40" shape="529.60,-1.60 544.00,-1.60"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="535.20,90.40 534.85,87.95 533.80,86.20 532.05,85.15 529.60,84.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="14.40" shape="535.20,90.40 535.20,76.00"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="14.40" shape="538.40,90.40 538.40,76.00"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="13.89" length="14.40" shape="544.00,84.80 529.60,84.80"/>
        <lane id=":C1_3_1" index="1" speed="13.89" length="14.40" shape="544.00,81.60 529.60,81.60"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="6.51" length="9.03" shape="544.00,81.60 541.55,81.25 539.80,80.20 538.75,78.45 538.40,76.00"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="13.89" length="14.40" shape="535.20,164.00 535.20,149.60"/>
        <lane id=":C2_0_1" index="1" speed="13.89" length="14.40" shape="538.40,164.00 538.40,149.60"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="6.51" length="9.03" shape="538.40,164.00 538.75,161.55 539.80,159.80 541.55,158.75 544.00,158.40"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="6.51" length="9.03" shape="529.60,155.20 532.05,154.85 533.80,153.80 534.85,152.05 535.20,149.60"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="13.89" length="14.40" shape="529.60,155.20 544.00,155.20"/>
        <lane id=":C2_4_1" index="1" speed="13.89" length="14.40" shape="529.60,158.40 544.00,158.40"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="535.20,250.40 534.85,247.95 533.80,246.20 532.05,245.15 529.60,244.80"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="14.40" shape="535.20,250.40 535.20,236.00"/>
        <lane id=":C3_1_1" index="1" speed="13.89" length="14.40" shape="538.40,250.40 538.40,236.00"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="13.89" length="14.40" shape="544.00,244.80 529.60,244.80"/>
        <lane id=":C3_3_1" index="1" speed="13.89" length="14.40" shape="544.00,241.60 529.60,241.60"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="6.51" length="9.03" shape="544.00,241.60 541.55,241.25 539.80,240.20 538.75,238.45 538.40,236.00"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="13.89" length="14.40" shape="535.20,324.00 535.20,309.60"/>
        <lane id=":C4_0_1" index="1" speed="13.89" length="14.40" shape="538.40,324.00 538.40,309.60"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="6.51" length="9.03" shape="538.40,324.00 538.75,321.55 539.80,319.80 541.55,318.75 544.00,318.40"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="6.51" length="9.03" shape="529.60,315.20 532.05,314.85 533.80,313.80 534.85,312.05 535.20,309.60"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="13.89" length="14.40" shape="529.60,315.20 544.00,315.20"/>
        <lane id=":C4_4_1" index="1" speed="13.89" length="14.40" shape="529.60,318.40 544.00,318.40"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="6.51" length="9.03" shape="535.20,410.40 534.85,407.95 533.80,406.20 532.05,405.15 529.60,404.80"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="13.89" length="14.40" shape="535.20,410.40 535.20,396.00"/>
        <lane id=":C5_1_1" index="1" speed="13.89" length="14.40" shape="538.40,410.40 538.40,396.00"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="13.89" length="14.40" shape="544.00,404.80 529.60,404.80"/>
        <lane id=":C5_3_1" index="1" speed="13.89" length="14.40" shape="544.00,401.60 529.60,401.60"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="6.51" length="9.03" shape="544.00,401.60 541.55,401.25 539.80,400.20 538.75,398.45 538.40,396.00"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="13.89" length="14.40" shape="535.20,484.00 535.20,469.60"/>
        <lane id=":C6_0_1" index="1" speed="13.89" length="14.40" shape="538.40,484.00 538.40,469.60"/>
    </edge>
    <edge id=":C6_2" function="internal">
        <lane id=":C6_2_0" index="0" speed="6.51" length="9.03" shape="538.40,484.00 538.75,481.55 539.80,479.80 541.55,478.75 544.00,478.40"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="6.51" length="9.03" shape="529.60,475.20 532.05,474.85 533.80,473.80 534.85,472.05 535.20,469.60"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="13.89" length="14.40" shape="529.60,475.20 544.00,475.20"/>
        <lane id=":C6_4_1" index="1" speed="13.89" length="14.40" shape="529.60,478.40 544.00,478.40"/>
    </edge>
    <edge id=":C7_0" function="internal">
        <lane id=":C7_0_0" index="0" speed="13.89" length="14.40" shape="544.00,564.80 529.60,564.80"/>
        <lane id=":C7_0_1" index="1" speed="13.89" length="14.40" shape="544.00,561.60 529.60,561.60"/>
    </edge>
    <edge id=":C7_2" function="internal">
        <lane id=":C7_2_0" index="0" speed="8.10" length="2.37" shape="544.00,561.60 541.73,560.91"/>
    </edge>
    <edge id=":C7_6" function="internal">
        <lane id=":C7_6_0" index="0" speed="8.10" length="12.20" shape="541.73,560.91 541.55,560.85 539.80,558.60 538.75,554.85 538.40,549.60"/>
    </edge>
    <edge id=":C7_3" function="internal">
        <lane id=":C7_3_0" index="0" speed="6.51" length="9.03" shape="529.60,555.20 532.05,554.85 533.80,553.80 534.85,552.05 535.20,549.60"/>
    </edge>
    <edge id=":C7_4" function="internal">
        <lane id=":C7_4_0" index="0" speed="13.89" length="14.40" shape="529.60,555.20 544.00,555.20"/>
        <lane id=":C7_4_1" index="1" speed="13.89" length="14.40" shape="529.60,558.40 544.00,558.40"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="820.40,4.80 817.95,5.15 816.20,6.20 815.15,7.95 814.80,10.40"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="13.89" length="14.40" shape="820.40,4.80 806.00,4.80"/>
        <lane id=":D0_1_1" index="1" speed="13.89" length="14.40" shape="820.40,1.60 806.00,1.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="13.89" length="14.40" shape="806.00,-4.80 820.40,-4.80"/>
        <lane id=":D0_3_1" index="1" speed="13.89" length="14.40" shape="806.00,-1.60 820.40,-1.60"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="8.10" length="2.37" shape="806.00,-1.60 808.27,-0.91"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="8.10" length="12.20" shape="808.27,-0.91 808.45,-0.85 810.20,1.40 811.25,5.15 811.60,10.40"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="820.40,84.80 817.95,85.15 816.20,86.20 815.15,87.95 814.80,90.40"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="14.40" shape="820.40,84.80 806.00,84.80"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="14.40" shape="820.40,81.60 806.00,81.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="13.89" length="14.40" shape="814.80,76.00 814.80,90.40"/>
        <lane id=":D1_3_1" index="1" speed="13.89" length="14.40" shape="811.60,76.00 811.60,90.40"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="6.51" length="9.03" shape="811.60,76.00 811.25,78.45 810.20,80.20 808.45,81.25 806.00,81.60"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="814.80,149.60 815.15,152.05 816.20,153.80 817.95,154.85 820.40,155.20"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="14.40" shape="814.80,149.60 814.80,164.00"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="14.40" shape="811.60,149.60 811.60,164.00"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="13.89" length="14.40" shape="806.00,155.20 820.40,155.20"/>
        <lane id=":D2_3_1" index="1" speed="13.89" length="14.40" shape="806.00,158.40 820.40,158.40"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="6.51" length="9.03" shape="806.00,158.40 808.45,158.75 810.20,159.80 811.25,161.55 811.60,164.00"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="820.40,244.80 817.95,245.15 816.20,246.20 815.15,247.95 814.80,250.40"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="14.40" shape="820.40,244.80 806.00,244.80"/>
        <lane id=":D3_1_1" index="1" speed="13.89" length="14.40" shape="820.40,241.60 806.00,241.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="13.89" length="14.40" shape="814.80,236.00 814.80,250.40"/>
        <lane id=":D3_3_1" index="1" speed="13.89" length="14.40" shape="811.60,236.00 811.60,250.40"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="6.51" length="9.03" shape="811.60,236.00 811.25,238.45 810.20,240.20 808.45,241.25 806.00,241.60"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.51" length="9.03" shape="814.80,309.60 815.15,312.05 816.20,313.80 817.95,314.85 820.40,315.20"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="14.40" shape="814.80,309.60 814.80,324.00"/>
        <lane id=":D4_1_1" index="1" speed="13.89" length="14.40" shape="811.60,309.60 811.60,324.00"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="13.89" length="14.40" shape="806.00,315.20 820.40,315.20"/>
        <lane id=":D4_3_1" index="1" speed="13.89" length="14.40" shape="806.00,318.40 820.40,318.40"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="6.51" length="9.03" shape="806.00,318.40 808.45,318.75 810.20,319.80 811.25,321.55 811.60,324.00"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="6.51" length="9.03" shape="820.40,404.80 817.95,405.15 816.20,406.20 815.15,407.95 814.80,410.40"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="13.89" length="14.40" shape="820.40,404.80 806.00,404.80"/>
        <lane id=":D5_1_1" index="1" speed="13.89" length="14.40" shape="820.40,401.60 806.00,401.60"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="13.89" length="14.40" shape="814.80,396.00 814.80,410.40"/>
        <lane id=":D5_3_1" index="1" speed="13.89" length="14.40" shape="811.60,396.00 811.60,410.40"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="6.51" length="9.03" shape="811.60,396.00 811.25,398.45 810.20,400.20 808.45,401.25 806.00,401.60"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="6.51" length="9.03" shape="814.80,469.60 815.15,472.05 816.20,473.80 817.95,474.85 820.40,475.20"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="13.89" length="14.40" shape="814.80,469.60 814.80,484.00"/>
        <lane id=":D6_1_1" index="1" speed="13.89" length="14.40" shape="811.60,469.60 811.60,484.00"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="13.89" length="14.40" shape="806.00,475.20 820.40,475.20"/>
        <lane id=":D6_3_1" index="1" speed="13.89" length="14.40" shape="806.00,478.40 820.40,478.40"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" speed="6.51" length="9.03" shape="806.00,478.40 808.45,478.75 810.20,479.80 811.25,481.55 811.60,484.00"/>
    </edge>
    <edge id=":D7_0" function="internal">
        <lane id=":D7_0_0" index="0" speed="13.89" length="14.40" shape="820.40,564.80 806.00,564.80"/>
        <lane id=":D7_0_1" index="1" speed="13.89" length="14.40" shape="820.40,561.60 806.00,561.60"/>
    </edge>
    <edge id=":D7_2" function="internal">
        <lane id=":D7_2_0" index="0" speed="6.51" length="9.03" shape="814.80,549.60 815.15,552.05 816.20,553.80 817.95,554.85 820.40,555.20"/>
        <lane id=":D7_2_1" index="1" speed="8.00" length="14.19" shape="811.60,549.60 812.15,553.45 813.80,556.20 816.55,557.85 820.40,558.40"/>
    </edge>
    <edge id=":D7_4" function="internal">
        <lane id=":D7_4_0" index="0" speed="8.10" length="14.57" shape="811.60,549.60 811.25,554.85 810.20,558.60 808.45,560.85 806.00,561.60"/>
    </edge>
    <edge id=":D7_5" function="internal">
        <lane id=":D7_5_0" index="0" speed="13.89" length="14.40" shape="806.00,555.20 820.40,555.20"/>
        <lane id=":D7_5_1" index="1" speed="13.89" length="14.40" shape="806.00,558.40 820.40,558.40"/>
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
        <lane id=":E1_1_0" index="0" speed="13.89" length="14.40" shape="1075.20,90.40 1075.20,76.00"/>
        <lane id=":E1_1_1" index="1" speed="13.89" length="14.40" shape="1078.40,90.40 1078.40,76.00"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="13.89" length="14.40" shape="1084.80,76.00 1084.80,90.40"/>
        <lane id=":E1_3_1" index="1" speed="13.89" length="14.40" shape="1081.60,76.00 1081.60,90.40"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="8.10" length="2.37" shape="1081.60,76.00 1080.91,78.27"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="8.10" length="12.20" shape="1080.91,78.27 1080.85,78.45 1078.60,80.20 1074.85,81.25 1069.60,81.60"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="13.89" length="14.40" shape="1075.20,164.00 1075.20,149.60"/>
        <lane id=":E2_0_1" index="1" speed="13.89" length="14.40" shape="1078.40,164.00 1078.40,149.60"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" speed="13.89" length="14.40" shape="1084.80,149.60 1084.80,164.00"/>
        <lane id=":E2_2_1" index="1" speed="13.89" length="14.40" shape="1081.60,149.60 1081.60,164.00"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="6.51" length="9.03" shape="1069.60,155.20 1072.05,154.85 1073.80,153.80 1074.85,152.05 1075.20,149.60"/>
        <lane id=":E2_4_1" index="1" speed="8.00" length="14.19" shape="1069.60,158.40 1073.45,157.85 1076.20,156.20 1077.85,153.45 1078.40,149.60"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="8.10" length="14.57" shape="1069.60,158.40 1074.85,158.75 1078.60,159.80 1080.85,161.55 1081.60,164.00"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" shape="1075.20,250.40 1074.85,247.95 1073.80,246.20 1072.05,245.15 1069.60,244.80"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="14.40" shape="1075.20,250.40 1075.20,236.00"/>
        <lane id=":E3_1_1" index="1" speed="13.89" length="14.40" shape="1078.40,250.40 1078.40,236.00"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="13.89" length="14.40" shape="1084.80,236.00 1084.80,250.40"/>
        <lane id=":E3_3_1" index="1" speed="13.89" length="14.40" shape="1081.60,236.00 1081.60,250.40"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="8.10" length="2.37" shape="1081.60,236.00 1080.91,238.27"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="8.10" length="12.20" shape="1080.91,238.27 1080.85,238.45 1078.60,240.20 1074.85,241.25 1069.60,241.60"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="13.89" length="14.40" shape="1075.20,324.00 1075.20,309.60"/>
        <lane id=":E4_0_1" index="1" speed="13.89" length="14.40" shape="1078.40,324.00 1078.40,309.60"/>
    </edge>
    <edge id=":E4_2" function="internal">
        <lane id=":E4_2_0" index="0" speed="13.89" length="14.40" shape="1084.80,309.60 1084.80,324.00"/>
        <lane id=":E4_2_1" index="1" speed="13.89" length="14.40" shape="1081.60,309.60 1081.60,324.00"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="6.51" length="9.03" shape="1069.60,315.20 1072.05,314.85 1073.80,313.80 1074.85,312.05 1075.20,309.60"/>
        <lane id=":E4_4_1" index="1" speed="8.00" length="14.19" shape="1069.60,318.40 1073.45,317.85 1076.20,316.20 1077.85,313.45 1078.40,309.60"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" speed="8.10" length="14.57" shape="1069.60,318.40 1074.85,318.75 1078.60,319.80 1080.85,321.55 1081.60,324.00"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" speed="6.51" length="9.03" shape="1075.20,410.40 1074.85,407.95 1073.80,406.20 1072.05,405.15 1069.60,404.80"/>
    </edge>
    <edge id=":E5_1" function="internal">
        <lane id=":E5_1_0" index="0" speed="13.89" length="14.40" shape="1075.20,410.40 1075.20,396.00"/>
        <lane id=":E5_1_1" index="1" speed="13.89" length="14.40" shape="1078.40,410.40 1078.40,396.00"/>
    </edge>
    <edge id=":E5_3" function="internal">
        <lane id=":E5_3_0" index="0" speed="13.89" length="14.40" shape="1084.80,396.00 1084.80,410.40"/>
        <lane id=":E5_3_1" index="1" speed="13.89" length="14.40" shape="1081.60,396.00 1081.60,410.40"/>
    </edge>
    <edge id=":E5_5" function="internal">
        <lane id=":E5_5_0" index="0" speed="8.10" length="2.37" shape="1081.60,396.00 1080.91,398.27"/>
    </edge>
    <edge id=":E5_6" function="internal">
        <lane id=":E5_6_0" index="0" speed="8.10" length="12.20" shape="1080.91,398.27 1080.85,398.45 1078.60,400.20 1074.85,401.25 1069.60,401.60"/>
    </edge>
    <edge id=":E6_0" function="internal">
        <lane id=":E6_0_0" index="0" speed="13.89" length="14.40" shape="1075.20,484.00 1075.20,469.60"/>
        <lane id=":E6_0_1" index="1" speed="13.89" length="14.40" shape="1078.40,484.00 1078.40,469.60"/>
    </edge>
    <edge id=":E6_2" function="internal">
        <lane id=":E6_2_0" index="0" speed="13.89" length="14.40" shape="1084.80,469.60 1084.80,484.00"/>
        <lane id=":E6_2_1" index="1" speed="13.89" length="14.40" shape="1081.60,469.60 1081.60,484.00"/>
    </edge>
    <edge id=":E6_4" function="internal">
        <lane id=":E6_4_0" index="0" speed="6.51" length="9.03" shape="1069.60,475.20 1072.05,474.85 1073.80,473.80 1074.85,472.05 1075.20,469.60"/>
        <lane id=":E6_4_1" index="1" speed="8.00" length="14.19" shape="1069.60,478.40 1073.45,477.85 1076.20,476.20 1077.85,473.45 1078.40,469.60"/>
    </edge>
    <edge id=":E6_6" function="internal">
        <lane id=":E6_6_0" index="0" speed="8.10" length="14.57" shape="1069.60,478.40 1074.85,478.75 1078.60,479.80 1080.85,481.55 1081.60,484.00"/>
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
        <lane id="A0A1_0" index="0" speed="13.89" length="69.60" shape="4.80,6.40 4.80,76.00"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="69.60" shape="1.60,6.40 1.60,76.00"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="259.60" shape="6.40,-4.80 266.00,-4.80"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="259.60" shape="6.40,-1.60 266.00,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="69.60" shape="-4.80,76.00 -4.80,6.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="69.60" shape="-1.60,76.00 -1.60,6.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="59.20" shape="4.80,90.40 4.80,149.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="59.20" shape="1.60,90.40 1.60,149.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="59.20" shape="-4.80,149.60 -4.80,90.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="59.20" shape="-1.60,149.60 -1.60,90.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="72.00" shape="4.80,164.00 4.80,236.00"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="72.00" shape="1.60,164.00 1.60,236.00"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="255.60" shape="10.40,155.20 266.00,155.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="255.60" shape="10.40,158.40 266.00,158.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="72.00" shape="-4.80,236.00 -4.80,164.00"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="72.00" shape="-1.60,236.00 -1.60,164.00"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="13.89" length="59.20" shape="4.80,250.40 4.80,309.60"/>
        <lane id="A3A4_1" index="1" speed="13.89" length="59.20" shape="1.60,250.40 1.60,309.60"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" speed="13.89" length="59.20" shape="-4.80,309.60 -4.80,250.40"/>
        <lane id="A4A3_1" index="1" speed="13.89" length="59.20" shape="-1.60,309.60 -1.60,250.40"/>
    </edge>
    <edge id="A4A5" from="A4" to="A5" priority="-1">
        <lane id="A4A5_0" index="0" speed="13.89" length="72.00" shape="4.80,324.00 4.80,396.00"/>
        <lane id="A4A5_1" index="1" speed="13.89" length="72.00" shape="1.60,324.00 1.60,396.00"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="13.89" length="255.60" shape="10.40,315.20 266.00,315.20"/>
        <lane id="A4B4_1" index="1" speed="13.89" length="255.60" shape="10.40,318.40 266.00,318.40"/>
    </edge>
    <edge id="A5A4" from="A5" to="A4" priority="-1">
        <lane id="A5A4_0" index="0" speed="13.89" length="72.00" shape="-4.80,396.00 -4.80,324.00"/>
        <lane id="A5A4_1" index="1" speed="13.89" length="72.00" shape="-1.60,396.00 -1.60,324.00"/>
    </edge>
    <edge id="A5A6" from="A5" to="A6" priority="-1">
        <lane id="A5A6_0" index="0" speed="13.89" length="59.20" shape="4.80,410.40 4.80,469.60"/>
        <lane id="A5A6_1" index="1" speed="13.89" length="59.20" shape="1.60,410.40 1.60,469.60"/>
    </edge>
    <edge id="A6A5" from="A6" to="A5" priority="-1">
        <lane id="A6A5_0" index="0" speed="13.89" length="59.20" shape="-4.80,469.60 -4.80,410.40"/>
        <lane id="A6A5_1" index="1" speed="13.89" length="59.20" shape="-1.60,469.60 -1.60,410.40"/>
    </edge>
    <edge id="A6A7" from="A6" to="A7" priority="-1">
        <lane id="A6A7_0" index="0" speed="13.89" length="69.60" shape="4.80,484.00 4.80,553.60"/>
        <lane id="A6A7_1" index="1" speed="13.89" length="69.60" shape="1.60,484.00 1.60,553.60"/>
    </edge>
    <edge id="A6B6" from="A6" to="B6" priority="-1">
        <lane id="A6B6_0" index="0" speed="13.89" length="255.60" shape="10.40,475.20 266.00,475.20"/>
        <lane id="A6B6_1" index="1" speed="13.89" length="255.60" shape="10.40,478.40 266.00,478.40"/>
    </edge>
    <edge id="A7A6" from="A7" to="A6" priority="-1">
        <lane id="A7A6_0" index="0" speed="13.89" length="69.60" shape="-4.80,553.60 -4.80,484.00"/>
        <lane id="A7A6_1" index="1" speed="13.89" length="69.60" shape="-1.60,553.60 -1.60,484.00"/>
    </edge>
    <edge id="A7B7" from="A7" to="B7" priority="-1">
        <lane id="A7B7_0" index="0" speed="13.89" length="259.60" shape="6.40,555.20 266.00,555.20"/>
        <lane id="A7B7_1" index="1" speed="13.89" length="259.60" shape="6.40,558.40 266.00,558.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="259.60" shape="266.00,4.80 6.40,4.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="259.60" shape="266.00,1.60 6.40,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="65.60" shape="274.80,10.40 274.80,76.00"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="65.60" shape="271.60,10.40 271.60,76.00"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="249.20" shape="280.40,-4.80 529.60,-4.80"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="249.20" shape="280.40,-1.60 529.60,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="255.60" shape="266.00,84.80 10.40,84.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="255.60" shape="266.00,81.60 10.40,81.60"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="59.20" shape="274.80,90.40 274.80,149.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="59.20" shape="271.60,90.40 271.60,149.60"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="72.00" shape="274.80,164.00 274.80,236.00"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="72.00" shape="271.60,164.00 271.60,236.00"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="249.20" shape="280.40,155.20 529.60,155.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="249.20" shape="280.40,158.40 529.60,158.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="255.60" shape="266.00,244.80 10.40,244.80"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="255.60" shape="266.00,241.60 10.40,241.60"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="59.20" shape="274.80,250.40 274.80,309.60"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="59.20" shape="271.60,250.40 271.60,309.60"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="72.00" shape="274.80,324.00 274.80,396.00"/>
        <lane id="B4B5_1" index="1" speed="13.89" length="72.00" shape="271.60,324.00 271.60,396.00"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="249.20" shape="280.40,315.20 529.60,315.20"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="249.20" shape="280.40,318.40 529.60,318.40"/>
    </edge>
    <edge id="B5A5" from="B5" to="A5" priority="-1">
        <lane id="B5A5_0" index="0" speed="13.89" length="255.60" shape="266.00,404.80 10.40,404.80"/>
        <lane id="B5A5_1" index="1" speed="13.89" length="255.60" shape="266.00,401.60 10.40,401.60"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="13.89" length="59.20" shape="274.80,410.40 274.80,469.60"/>
        <lane id="B5B6_1" index="1" speed="13.89" length="59.20" shape="271.60,410.40 271.60,469.60"/>
    </edge>
    <edge id="B6B7" from="B6" to="B7" priority="-1">
        <lane id="B6B7_0" index="0" speed="13.89" length="65.60" shape="274.80,484.00 274.80,549.60"/>
        <lane id="B6B7_1" index="1" speed="13.89" length="65.60" shape="271.60,484.00 271.60,549.60"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="13.89" length="249.20" shape="280.40,475.20 529.60,475.20"/>
        <lane id="B6C6_1" index="1" speed="13.89" length="249.20" shape="280.40,478.40 529.60,478.40"/>
    </edge>
    <edge id="B7A7" from="B7" to="A7" priority="-1">
        <lane id="B7A7_0" index="0" speed="13.89" length="259.60" shape="266.00,564.80 6.40,564.80"/>
        <lane id="B7A7_1" index="1" speed="13.89" length="259.60" shape="266.00,561.60 6.40,561.60"/>
    </edge>
    <edge id="B7C7" from="B7" to="C7" priority="-1">
        <lane id="B7C7_0" index="0" speed="13.89" length="249.20" shape="280.40,555.20 529.60,555.20"/>
        <lane id="B7C7_1" index="1" speed="13.89" length="249.20" shape="280.40,558.40 529.60,558.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="249.20" shape="529.60,4.80 280.40,4.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="249.20" shape="529.60,1.60 280.40,1.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="262.00" shape="544.00,-4.80 806.00,-4.80"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="262.00" shape="544.00,-1.60 806.00,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="249.20" shape="529.60,84.80 280.40,84.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="249.20" shape="529.60,81.60 280.40,81.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="65.60" shape="535.20,76.00 535.20,10.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="65.60" shape="538.40,76.00 538.40,10.40"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="59.20" shape="535.20,149.60 535.20,90.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="59.20" shape="538.40,149.60 538.40,90.40"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="262.00" shape="544.00,155.20 806.00,155.20"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="262.00" shape="544.00,158.40 806.00,158.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="249.20" shape="529.60,244.80 280.40,244.80"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="249.20" shape="529.60,241.60 280.40,241.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="72.00" shape="535.20,236.00 535.20,164.00"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="72.00" shape="538.40,236.00 538.40,164.00"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="59.20" shape="535.20,309.60 535.20,250.40"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="59.20" shape="538.40,309.60 538.40,250.40"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="262.00" shape="544.00,315.20 806.00,315.20"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="262.00" shape="544.00,318.40 806.00,318.40"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="249.20" shape="529.60,404.80 280.40,404.80"/>
        <lane id="C5B5_1" index="1" speed="13.89" length="249.20" shape="529.60,401.60 280.40,401.60"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="72.00" shape="535.20,396.00 535.20,324.00"/>
        <lane id="C5C4_1" index="1" speed="13.89" length="72.00" shape="538.40,396.00 538.40,324.00"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" speed="13.89" length="59.20" shape="535.20,469.60 535.20,410.40"/>
        <lane id="C6C5_1" index="1" speed="13.89" length="59.20" shape="538.40,469.60 538.40,410.40"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" speed="13.89" length="262.00" shape="544.00,475.20 806.00,475.20"/>
        <lane id="C6D6_1" index="1" speed="13.89" length="262.00" shape="544.00,478.40 806.00,478.40"/>
    </edge>
    <edge id="C7B7" from="C7" to="B7" priority="-1">
        <lane id="C7B7_0" index="0" speed="13.89" length="249.20" shape="529.60,564.80 280.40,564.80"/>
        <lane id="C7B7_1" index="1" speed="13.89" length="249.20" shape="529.60,561.60 280.40,561.60"/>
    </edge>
    <edge id="C7C6" from="C7" to="C6" priority="-1">
        <lane id="C7C6_0" index="0" speed="13.89" length="65.60" shape="535.20,549.60 535.20,484.00"/>
        <lane id="C7C6_1" index="1" speed="13.89" length="65.60" shape="538.40,549.60 538.40,484.00"/>
    </edge>
    <edge id="C7D7" from="C7" to="D7" priority="-1">
        <lane id="C7D7_0" index="0" speed="13.89" length="262.00" shape="544.00,555.20 806.00,555.20"/>
        <lane id="C7D7_1" index="1" speed="13.89" length="262.00" shape="544.00,558.40 806.00,558.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="262.00" shape="806.00,4.80 544.00,4.80"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="262.00" shape="806.00,1.60 544.00,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="65.60" shape="814.80,10.40 814.80,76.00"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="65.60" shape="811.60,10.40 811.60,76.00"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="253.20" shape="820.40,-4.80 1073.60,-4.80"/>
        <lane id="D0E0_1" index="1" speed="13.89" length="253.20" shape="820.40,-1.60 1073.60,-1.60"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="262.00" shape="806.00,84.80 544.00,84.80"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="262.00" shape="806.00,81.60 544.00,81.60"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="59.20" shape="814.80,90.40 814.80,149.60"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="59.20" shape="811.60,90.40 811.60,149.60"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="72.00" shape="814.80,164.00 814.80,236.00"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="72.00" shape="811.60,164.00 811.60,236.00"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="249.20" shape="820.40,155.20 1069.60,155.20"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="249.20" shape="820.40,158.40 1069.60,158.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="262.00" shape="806.00,244.80 544.00,244.80"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="262.00" shape="806.00,241.60 544.00,241.60"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="59.20" shape="814.80,250.40 814.80,309.60"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="59.20" shape="811.60,250.40 811.60,309.60"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="72.00" shape="814.80,324.00 814.80,396.00"/>
        <lane id="D4D5_1" index="1" speed="13.89" length="72.00" shape="811.60,324.00 811.60,396.00"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="249.20" shape="820.40,315.20 1069.60,315.20"/>
        <lane id="D4E4_1" index="1" speed="13.89" length="249.20" shape="820.40,318.40 1069.60,318.40"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="262.00" shape="806.00,404.80 544.00,404.80"/>
        <lane id="D5C5_1" index="1" speed="13.89" length="262.00" shape="806.00,401.60 544.00,401.60"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" speed="13.89" length="59.20" shape="814.80,410.40 814.80,469.60"/>
        <lane id="D5D6_1" index="1" speed="13.89" length="59.20" shape="811.60,410.40 811.60,469.60"/>
    </edge>
    <edge id="D6D7" from="D6" to="D7" priority="-1">
        <lane id="D6D7_0" index="0" speed="13.89" length="65.60" shape="814.80,484.00 814.80,549.60"/>
        <lane id="D6D7_1" index="1" speed="13.89" length="65.60" shape="811.60,484.00 811.60,549.60"/>
    </edge>
    <edge id="D6E6" from="D6" to="E6" priority="-1">
        <lane id="D6E6_0" index="0" speed="13.89" length="249.20" shape="820.40,475.20 1069.60,475.20"/>
        <lane id="D6E6_1" index="1" speed="13.89" length="249.20" shape="820.40,478.40 1069.60,478.40"/>
    </edge>
    <edge id="D7C7" from="D7" to="C7" priority="-1">
        <lane id="D7C7_0" index="0" speed="13.89" length="262.00" shape="806.00,564.80 544.00,564.80"/>
        <lane id="D7C7_1" index="1" speed="13.89" length="262.00" shape="806.00,561.60 544.00,561.60"/>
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
        <lane id="E0E1_0" index="0" speed="13.89" length="69.60" shape="1084.80,6.40 1084.80,76.00"/>
        <lane id="E0E1_1" index="1" speed="13.89" length="69.60" shape="1081.60,6.40 1081.60,76.00"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="249.20" shape="1069.60,84.80 820.40,84.80"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="249.20" shape="1069.60,81.60 820.40,81.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="69.60" shape="1075.20,76.00 1075.20,6.40"/>
        <lane id="E1E0_1" index="1" speed="13.89" length="69.60" shape="1078.40,76.00 1078.40,6.40"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="59.20" shape="1084.80,90.40 1084.80,149.60"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="59.20" shape="1081.60,90.40 1081.60,149.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="59.20" shape="1075.20,149.60 1075.20,90.40"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="59.20" shape="1078.40,149.60 1078.40,90.40"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="72.00" shape="1084.80,164.00 1084.80,236.00"/>
        <lane id="E2E3_1" index="1" speed="13.89" length="72.00" shape="1081.60,164.00 1081.60,236.00"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="249.20" shape="1069.60,244.80 820.40,244.80"/>
        <lane id="E3D3_1" index="1" speed="13.89" length="249.20" shape="1069.60,241.60 820.40,241.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="72.00" shape="1075.20,236.00 1075.20,164.00"/>
        <lane id="E3E2_1" index="1" speed="13.89" length="72.00" shape="1078.40,236.00 1078.40,164.00"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="59.20" shape="1084.80,250.40 1084.80,309.60"/>
        <lane id="E3E4_1" index="1" speed="13.89" length="59.20" shape="1081.60,250.40 1081.60,309.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="59.20" shape="1075.20,309.60 1075.20,250.40"/>
        <lane id="E4E3_1" index="1" speed="13.89" length="59.20" shape="1078.40,309.60 1078.40,250.40"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="-1">
        <lane id="E4E5_0" index="0" speed="13.89" length="72.00" shape="1084.80,324.00 1084.80,396.00"/>
        <lane id="E4E5_1" index="1" speed="13.89" length="72.00" shape="1081.60,324.00 1081.60,396.00"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="-1">
        <lane id="E5D5_0" index="0" speed="13.89" length="249.20" shape="1069.60,404.80 820.40,404.80"/>
        <lane id="E5D5_1" index="1" speed="13.89" length="249.20" shape="1069.60,401.60 820.40,401.60"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="-1">
        <lane id="E5E4_0" index="0" speed="13.89" length="72.00" shape="1075.20,396.00 1075.20,324.00"/>
        <lane id="E5E4_1" index="1" speed="13.89" length="72.00" shape="1078.40,396.00 1078.40,324.00"/>
    </edge>
    <edge id="E5E6" from="E5" to="E6" priority="-1">
        <lane id="E5E6_0" index="0" speed="13.89" length="59.20" shape="1084.80,410.40 1084.80,469.60"/>
        <lane id="E5E6_1" index="1" speed="13.89" length="59.20" shape="1081.60,410.40 1081.60,469.60"/>
    </edge>
    <edge id="E6E5" from="E6" to="E5" priority="-1">
        <lane id="E6E5_0" index="0" speed="13.89" length="59.20" shape="1075.20,469.60 1075.20,410.40"/>
        <lane id="E6E5_1" index="1" speed="13.89" length="59.20" shape="1078.40,469.60 1078.40,410.40"/>
    </edge>
    <edge id="E6E7" from="E6" to="E7" priority="-1">
        <lane id="E6E7_0" index="0" speed="13.89" length="69.60" shape="1084.80,484.00 1084.80,553.60"/>
        <lane id="E6E7_1" index="1" speed="13.89" length="69.60" shape="1081.60,484.00 1081.60,553.60"/>
    </edge>
    <edge id="E7D7" from="E7" to="D7" priority="-1">
        <lane id="E7D7_0" index="0" speed="13.89" length="253.20" shape="1073.60,564.80 820.40,564.80"/>
        <lane id="E7D7_1" index="1" speed="13.89" length="253.20" shape="1073.60,561.60 820.40,561.60"/>
    </edge>
    <edge id="E7E6" from="E7" to="E6" priority="-1">
        <lane id="E7E6_0" index="0" speed="13.89" length="69.60" shape="1075.20,553.60 1075.20,484.00"/>
        <lane id="E7E6_1" index="1" speed="13.89" length="69.60" shape="1078.40,553.60 1078.40,484.00"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="90" state="GGGG"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGrrrGG"/>
        <phase duration="3"  state="yyrrryy"/>
        <phase duration="42" state="rrGGGrr"/>
        <phase duration="3"  state="rryyyrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="82" state="GGgGGG"/>
        <phase duration="3"  state="yyyyyy"/>
        <phase duration="5"  state="rrrrrr"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGrrrGG"/>
        <phase duration="3"  state="yyrrryy"/>
        <phase duration="42" state="rrGGGrr"/>
        <phase duration="3"  state="rryyyrr"/>
    </tlLogic>
    <tlLogic id="A4" type="static" programID="0" offset="0">
        <phase duration="82" state="GGgGGG"/>
        <phase duration="3"  state="yyyyyy"/>
        <phase duration="5"  state="rrrrrr"/>
    </tlLogic>
    <tlLogic id="A5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGrrrGG"/>
        <phase duration="3"  state="yyrrryy"/>
        <phase duration="42" state="rrGGGrr"/>
        <phase duration="3"  state="rryyyrr"/>
    </tlLogic>
    <tlLogic id="A6" type="static" programID="0" offset="0">
        <phase duration="82" state="GGgGGG"/>
        <phase duration="3"  state="yyyyyy"/>
        <phase duration="5"  state="rrrrrr"/>
    </tlLogic>
    <tlLogic id="A7" type="static" programID="0" offset="0">
        <phase duration="90" state="GGGG"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="82" state="GGGGGg"/>
        <phase duration="3"  state="yyyyyy"/>
        <phase duration="5"  state="rrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="B5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="B6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="B7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGrrrGG"/>
        <phase duration="3"  state="yyrrryy"/>
        <phase duration="42" state="rrGGGrr"/>
        <phase duration="3"  state="rryyyrr"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGG"/>
        <phase duration="3"  state="rrryyyy"/>
        <phase duration="42" state="GGGrrrr"/>
        <phase duration="3"  state="yyyrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="C6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="C7" type="static" programID="0" offset="0">
        <phase duration="82" state="GGgGGG"/>
        <phase duration="3"  state="yyyyyy"/>
        <phase duration="5"  state="rrrrrr"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="82" state="GGGGGg"/>
        <phase duration="3"  state="yyyyyy"/>
        <phase duration="5"  state="rrrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="D5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="D6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGrrr"/>
        <phase duration="3"  state="yyyrrr"/>
        <phase duration="42" state="rrrGGG"/>
        <phase duration="3"  state="rrryyy"/>
    </tlLogic>
    <tlLogic id="D7" type="static" programID="0" offset="0">
        <phase duration="42" state="GGrrrGG"/>
        <phase duration="3"  state="yyrrryy"/>
        <phase duration="42" state="rrGGGrr"/>
        <phase duration="3"  state="rryyyrr"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="90" state="GGGG"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="82" state="GGGGGg"/>
        <phase duration="3"  state="yyyyyy"/>
        <phase duration="5"  state="rrrrrr"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGrrr"/>
        <phase duration="3"  state="yyyyrrr"/>
        <phase duration="42" state="rrrrGGG"/>
        <phase duration="3"  state="rrrryyy"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="82" state="GGGGGg"/>
        <phase duration="3"  state="yyyyyy"/>
        <phase duration="5"  state="rrrrrr"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGrrr"/>
        <phase duration="3"  state="yyyyrrr"/>
        <phase duration="42" state="rrrrGGG"/>
        <phase duration="3"  state="rrrryyy"/>
    </tlLogic>
    <tlLogic id="E5" type="static" programID="0" offset="0">
        <phase duration="82" state="GGGGGg"/>
        <phase duration="3"  state="yyyyyy"/>
        <phase duration="5"  state="rrrrrr"/>
    </tlLogic>
    <tlLogic id="E6" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGrrr"/>
        <phase duration="3"  state="yyyyrrr"/>
        <phase duration="42" state="rrrrGGG"/>
        <phase duration="3"  state="rrrryyy"/>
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
    <junction id="A1" type="traffic_light" x="0.00" y="80.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_2_0 :A1_2_1 :A1_4_0 :A1_5_0 :A1_5_1" shape="-6.40,90.40 6.40,90.40 6.84,88.18 7.40,87.40 8.18,86.84 9.18,86.51 10.40,86.40 10.40,80.00 8.18,79.56 7.40,79.00 6.84,78.22 6.51,77.22 6.40,76.00 -6.40,76.00">
        <request index="0" response="0000000" foes="0010000" cont="0"/>
        <request index="1" response="0000000" foes="0010000" cont="0"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1100000" foes="1100000" cont="0"/>
        <request index="4" response="1100011" foes="1100011" cont="0"/>
        <request index="5" response="0000000" foes="0011100" cont="0"/>
        <request index="6" response="0000000" foes="0011100" cont="0"/>
    </junction>
    <junction id="A2" type="traffic_light" x="0.00" y="160.00" incLanes="A3A2_0 A3A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_6_0 :A2_3_0 :A2_4_0 :A2_4_1" shape="-6.40,164.00 6.40,164.00 6.84,161.78 7.40,161.00 8.18,160.44 9.18,160.11 10.40,160.00 10.40,153.60 8.18,153.16 7.40,152.60 6.84,151.82 6.51,150.82 6.40,149.60 -6.40,149.60">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="110000" foes="110000" cont="1"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000000" foes="000100" cont="0"/>
    </junction>
    <junction id="A3" type="traffic_light" x="0.00" y="240.00" incLanes="A4A3_0 A4A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_2_0 :A3_2_1 :A3_4_0 :A3_5_0 :A3_5_1" shape="-6.40,250.40 6.40,250.40 6.84,248.18 7.40,247.40 8.18,246.84 9.18,246.51 10.40,246.40 10.40,240.00 8.18,239.56 7.40,239.00 6.84,238.22 6.51,237.22 6.40,236.00 -6.40,236.00">
        <request index="0" response="0000000" foes="0010000" cont="0"/>
        <request index="1" response="0000000" foes="0010000" cont="0"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1100000" foes="1100000" cont="0"/>
        <request index="4" response="1100011" foes="1100011" cont="0"/>
        <request index="5" response="0000000" foes="0011100" cont="0"/>
        <request index="6" response="0000000" foes="0011100" cont="0"/>
    </junction>
    <junction id="A4" type="traffic_light" x="0.00" y="320.00" incLanes="A5A4_0 A5A4_1 A3A4_0 A3A4_1" intLanes=":A4_0_0 :A4_0_1 :A4_6_0 :A4_3_0 :A4_4_0 :A4_4_1" shape="-6.40,324.00 6.40,324.00 6.84,321.78 7.40,321.00 8.18,320.44 9.18,320.11 10.40,320.00 10.40,313.60 8.18,313.16 7.40,312.60 6.84,311.82 6.51,310.82 6.40,309.60 -6.40,309.60">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="110000" foes="110000" cont="1"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000000" foes="000100" cont="0"/>
    </junction>
    <junction id="A5" type="traffic_light" x="0.00" y="400.00" incLanes="A6A5_0 A6A5_1 B5A5_0 B5A5_1 A4A5_0 A4A5_1" intLanes=":A5_0_0 :A5_0_1 :A5_2_0 :A5_2_1 :A5_4_0 :A5_5_0 :A5_5_1" shape="-6.40,410.40 6.40,410.40 6.84,408.18 7.40,407.40 8.18,406.84 9.18,406.51 10.40,406.40 10.40,400.00 8.18,399.56 7.40,399.00 6.84,398.22 6.51,397.22 6.40,396.00 -6.40,396.00">
        <request index="0" response="0000000" foes="0010000" cont="0"/>
        <request index="1" response="0000000" foes="0010000" cont="0"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1100000" foes="1100000" cont="0"/>
        <request index="4" response="1100011" foes="1100011" cont="0"/>
        <request index="5" response="0000000" foes="0011100" cont="0"/>
        <request index="6" response="0000000" foes="0011100" cont="0"/>
    </junction>
    <junction id="A6" type="traffic_light" x="0.00" y="480.00" incLanes="A7A6_0 A7A6_1 A5A6_0 A5A6_1" intLanes=":A6_0_0 :A6_0_1 :A6_6_0 :A6_3_0 :A6_4_0 :A6_4_1" shape="-6.40,484.00 6.40,484.00 6.84,481.78 7.40,481.00 8.18,480.44 9.18,480.11 10.40,480.00 10.40,473.60 8.18,473.16 7.40,472.60 6.84,471.82 6.51,470.82 6.40,469.60 -6.40,469.60">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="110000" foes="110000" cont="1"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000000" foes="000100" cont="0"/>
    </junction>
    <junction id="A7" type="traffic_light" x="0.00" y="560.00" incLanes="B7A7_0 B7A7_1 A6A7_0 A6A7_1" intLanes=":A7_0_0 :A7_0_1 :A7_2_0 :A7_2_1" shape="6.40,566.40 6.40,553.60 -6.40,553.60 -6.04,557.51 -4.98,560.71 -3.20,563.20 -0.71,564.98 2.49,566.04">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="270.00" y="0.00" incLanes="C0B0_0 C0B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_3_0 :B0_3_1 :B0_6_0" shape="270.00,10.40 276.40,10.40 276.84,8.18 277.40,7.40 278.18,6.84 279.18,6.51 280.40,6.40 280.40,-6.40 266.00,-6.40 266.00,6.40 268.22,6.84 269.00,7.40 269.56,8.18 269.89,9.18">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light" x="270.00" y="80.00" incLanes="C1B1_0 C1B1_1 B0B1_0 B0B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_3_0 :B1_3_1 :B1_5_0" shape="270.00,90.40 276.40,90.40 276.84,88.18 277.40,87.40 278.18,86.84 279.18,86.51 280.40,86.40 280.40,80.00 278.18,79.56 277.40,79.00 276.84,78.22 276.51,77.22 276.40,76.00 270.00,76.00 269.56,78.22 269.00,79.00 268.22,79.56 267.22,79.89 266.00,80.00 266.00,86.40 268.22,86.84 269.00,87.40 269.56,88.18 269.89,89.18">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="270.00" y="160.00" incLanes="B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_3_0 :B2_3_1 :B2_5_0" shape="270.00,164.00 276.40,164.00 276.84,161.78 277.40,161.00 278.18,160.44 279.18,160.11 280.40,160.00 280.40,153.60 278.18,153.16 277.40,152.60 276.84,151.82 276.51,150.82 276.40,149.60 270.00,149.60 269.56,151.82 269.00,152.60 268.22,153.16 267.22,153.49 266.00,153.60 266.00,160.00 268.22,160.44 269.00,161.00 269.56,161.78 269.89,162.78">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="270.00" y="240.00" incLanes="C3B3_0 C3B3_1 B2B3_0 B2B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_3_0 :B3_3_1 :B3_5_0" shape="270.00,250.40 276.40,250.40 276.84,248.18 277.40,247.40 278.18,246.84 279.18,246.51 280.40,246.40 280.40,240.00 278.18,239.56 277.40,239.00 276.84,238.22 276.51,237.22 276.40,236.00 270.00,236.00 269.56,238.22 269.00,239.00 268.22,239.56 267.22,239.89 266.00,240.00 266.00,246.40 268.22,246.84 269.00,247.40 269.56,248.18 269.89,249.18">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="B4" type="traffic_light" x="270.00" y="320.00" incLanes="B3B4_0 B3B4_1 A4B4_0 A4B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_3_0 :B4_3_1 :B4_5_0" shape="270.00,324.00 276.40,324.00 276.84,321.78 277.40,321.00 278.18,320.44 279.18,320.11 280.40,320.00 280.40,313.60 278.18,313.16 277.40,312.60 276.84,311.82 276.51,310.82 276.40,309.60 270.00,309.60 269.56,311.82 269.00,312.60 268.22,313.16 267.22,313.49 266.00,313.60 266.00,320.00 268.22,320.44 269.00,321.00 269.56,321.78 269.89,322.78">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="B5" type="traffic_light" x="270.00" y="400.00" incLanes="C5B5_0 C5B5_1 B4B5_0 B4B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_3_0 :B5_3_1 :B5_5_0" shape="270.00,410.40 276.40,410.40 276.84,408.18 277.40,407.40 278.18,406.84 279.18,406.51 280.40,406.40 280.40,400.00 278.18,399.56 277.40,399.00 276.84,398.22 276.51,397.22 276.40,396.00 270.00,396.00 269.56,398.22 269.00,399.00 268.22,399.56 267.22,399.89 266.00,400.00 266.00,406.40 268.22,406.84 269.00,407.40 269.56,408.18 269.89,409.18">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="B6" type="traffic_light" x="270.00" y="480.00" incLanes="B5B6_0 B5B6_1 A6B6_0 A6B6_1" intLanes=":B6_0_0 :B6_1_0 :B6_1_1 :B6_3_0 :B6_3_1 :B6_5_0" shape="270.00,484.00 276.40,484.00 276.84,481.78 277.40,481.00 278.18,480.44 279.18,480.11 280.40,480.00 280.40,473.60 278.18,473.16 277.40,472.60 276.84,471.82 276.51,470.82 276.40,469.60 270.00,469.60 269.56,471.82 269.00,472.60 268.22,473.16 267.22,473.49 266.00,473.60 266.00,480.00 268.22,480.44 269.00,481.00 269.56,481.78 269.89,482.78">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="B7" type="traffic_light" x="270.00" y="560.00" incLanes="C7B7_0 C7B7_1 B6B7_0 B6B7_1 A7B7_0 A7B7_1" intLanes=":B7_0_0 :B7_0_1 :B7_2_0 :B7_2_1 :B7_4_0 :B7_5_0 :B7_5_1" shape="280.40,566.40 280.40,553.60 278.18,553.16 277.40,552.60 276.84,551.82 276.51,550.82 276.40,549.60 270.00,549.60 269.56,551.82 269.00,552.60 268.22,553.16 267.22,553.49 266.00,553.60 266.00,566.40">
        <request index="0" response="0000000" foes="0010000" cont="0"/>
        <request index="1" response="0000000" foes="0010000" cont="0"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1100000" foes="1100000" cont="0"/>
        <request index="4" response="1100011" foes="1100011" cont="0"/>
        <request index="5" response="0000000" foes="0011100" cont="0"/>
        <request index="6" response="0000000" foes="0011100" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="540.00" y="0.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_3_0 :C0_3_1 :C0_5_0 :C0_5_1" shape="533.60,10.40 540.00,10.40 540.44,8.18 541.00,7.40 541.78,6.84 542.78,6.51 544.00,6.40 544.00,-6.40 529.60,-6.40 529.60,6.40 531.82,6.84 532.60,7.40 533.16,8.18 533.49,9.18">
        <request index="0" response="0011000" foes="0011000" cont="0"/>
        <request index="1" response="0011000" foes="0011000" cont="0"/>
        <request index="2" response="1111000" foes="1111000" cont="0"/>
        <request index="3" response="0000000" foes="0000111" cont="0"/>
        <request index="4" response="0000000" foes="0000111" cont="0"/>
        <request index="5" response="0000000" foes="0000100" cont="0"/>
        <request index="6" response="0000000" foes="0000100" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="540.00" y="80.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_3_0 :C1_3_1 :C1_5_0" shape="533.60,90.40 540.00,90.40 540.44,88.18 541.00,87.40 541.78,86.84 542.78,86.51 544.00,86.40 544.00,80.00 541.78,79.56 541.00,79.00 540.44,78.22 540.11,77.22 540.00,76.00 533.60,76.00 533.16,78.22 532.60,79.00 531.82,79.56 530.82,79.89 529.60,80.00 529.60,86.40 531.82,86.84 532.60,87.40 533.16,88.18 533.49,89.18">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="C2" type="traffic_light" x="540.00" y="160.00" incLanes="C3C2_0 C3C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_0_1 :C2_2_0 :C2_3_0 :C2_4_0 :C2_4_1" shape="533.60,164.00 540.00,164.00 540.44,161.78 541.00,161.00 541.78,160.44 542.78,160.11 544.00,160.00 544.00,153.60 541.78,153.16 541.00,152.60 540.44,151.82 540.11,150.82 540.00,149.60 533.60,149.60 533.16,151.82 532.60,152.60 531.82,153.16 530.82,153.49 529.60,153.60 529.60,160.00 531.82,160.44 532.60,161.00 533.16,161.78 533.49,162.78">
        <request index="0" response="111000" foes="111000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="110000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000111" cont="0"/>
        <request index="5" response="000000" foes="000111" cont="0"/>
    </junction>
    <junction id="C3" type="traffic_light" x="540.00" y="240.00" incLanes="C4C3_0 C4C3_1 D3C3_0 D3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_3_0 :C3_3_1 :C3_5_0" shape="533.60,250.40 540.00,250.40 540.44,248.18 541.00,247.40 541.78,246.84 542.78,246.51 544.00,246.40 544.00,240.00 541.78,239.56 541.00,239.00 540.44,238.22 540.11,237.22 540.00,236.00 533.60,236.00 533.16,238.22 532.60,239.00 531.82,239.56 530.82,239.89 529.60,240.00 529.60,246.40 531.82,246.84 532.60,247.40 533.16,248.18 533.49,249.18">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="C4" type="traffic_light" x="540.00" y="320.00" incLanes="C5C4_0 C5C4_1 B4C4_0 B4C4_1" intLanes=":C4_0_0 :C4_0_1 :C4_2_0 :C4_3_0 :C4_4_0 :C4_4_1" shape="533.60,324.00 540.00,324.00 540.44,321.78 541.00,321.00 541.78,320.44 542.78,320.11 544.00,320.00 544.00,313.60 541.78,313.16 541.00,312.60 540.44,311.82 540.11,310.82 540.00,309.60 533.60,309.60 533.16,311.82 532.60,312.60 531.82,313.16 530.82,313.49 529.60,313.60 529.60,320.00 531.82,320.44 532.60,321.00 533.16,321.78 533.49,322.78">
        <request index="0" response="111000" foes="111000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="110000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000111" cont="0"/>
        <request index="5" response="000000" foes="000111" cont="0"/>
    </junction>
    <junction id="C5" type="traffic_light" x="540.00" y="400.00" incLanes="C6C5_0 C6C5_1 D5C5_0 D5C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_1_1 :C5_3_0 :C5_3_1 :C5_5_0" shape="533.60,410.40 540.00,410.40 540.44,408.18 541.00,407.40 541.78,406.84 542.78,406.51 544.00,406.40 544.00,400.00 541.78,399.56 541.00,399.00 540.44,398.22 540.11,397.22 540.00,396.00 533.60,396.00 533.16,398.22 532.60,399.00 531.82,399.56 530.82,399.89 529.60,400.00 529.60,406.40 531.82,406.84 532.60,407.40 533.16,408.18 533.49,409.18">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="C6" type="traffic_light" x="540.00" y="480.00" incLanes="C7C6_0 C7C6_1 B6C6_0 B6C6_1" intLanes=":C6_0_0 :C6_0_1 :C6_2_0 :C6_3_0 :C6_4_0 :C6_4_1" shape="533.60,484.00 540.00,484.00 540.44,481.78 541.00,481.00 541.78,480.44 542.78,480.11 544.00,480.00 544.00,473.60 541.78,473.16 541.00,472.60 540.44,471.82 540.11,470.82 540.00,469.60 533.60,469.60 533.16,471.82 532.60,472.60 531.82,473.16 530.82,473.49 529.60,473.60 529.60,480.00 531.82,480.44 532.60,481.00 533.16,481.78 533.49,482.78">
        <request index="0" response="111000" foes="111000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="110000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="000000" foes="000111" cont="0"/>
        <request index="5" response="000000" foes="000111" cont="0"/>
    </junction>
    <junction id="C7" type="traffic_light" x="540.00" y="560.00" incLanes="D7C7_0 D7C7_1 B7C7_0 B7C7_1" intLanes=":C7_0_0 :C7_0_1 :C7_6_0 :C7_3_0 :C7_4_0 :C7_4_1" shape="544.00,566.40 544.00,553.60 541.78,553.16 541.00,552.60 540.44,551.82 540.11,550.82 540.00,549.60 533.60,549.60 533.16,551.82 532.60,552.60 531.82,553.16 530.82,553.49 529.60,553.60 529.60,566.40">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="110000" foes="110000" cont="1"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000100" cont="0"/>
        <request index="5" response="000000" foes="000100" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="810.00" y="0.00" incLanes="E0D0_0 E0D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_3_0 :D0_3_1 :D0_6_0" shape="810.00,10.40 816.40,10.40 816.84,8.18 817.40,7.40 818.18,6.84 819.18,6.51 820.40,6.40 820.40,-6.40 806.00,-6.40 806.00,6.40 808.22,6.84 809.00,7.40 809.56,8.18 809.89,9.18">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="810.00" y="80.00" incLanes="E1D1_0 E1D1_1 D0D1_0 D0D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_3_0 :D1_3_1 :D1_5_0" shape="810.00,90.40 816.40,90.40 816.84,88.18 817.40,87.40 818.18,86.84 819.18,86.51 820.40,86.40 820.40,80.00 818.18,79.56 817.40,79.00 816.84,78.22 816.51,77.22 816.40,76.00 810.00,76.00 809.56,78.22 809.00,79.00 808.22,79.56 807.22,79.89 806.00,80.00 806.00,86.40 808.22,86.84 809.00,87.40 809.56,88.18 809.89,89.18">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="D2" type="traffic_light" x="810.00" y="160.00" incLanes="D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_3_0 :D2_3_1 :D2_5_0" shape="810.00,164.00 816.40,164.00 816.84,161.78 817.40,161.00 818.18,160.44 819.18,160.11 820.40,160.00 820.40,153.60 818.18,153.16 817.40,152.60 816.84,151.82 816.51,150.82 816.40,149.60 810.00,149.60 809.56,151.82 809.00,152.60 808.22,153.16 807.22,153.49 806.00,153.60 806.00,160.00 808.22,160.44 809.00,161.00 809.56,161.78 809.89,162.78">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="D3" type="traffic_light" x="810.00" y="240.00" incLanes="E3D3_0 E3D3_1 D2D3_0 D2D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_3_0 :D3_3_1 :D3_5_0" shape="810.00,250.40 816.40,250.40 816.84,248.18 817.40,247.40 818.18,246.84 819.18,246.51 820.40,246.40 820.40,240.00 818.18,239.56 817.40,239.00 816.84,238.22 816.51,237.22 816.40,236.00 810.00,236.00 809.56,238.22 809.00,239.00 808.22,239.56 807.22,239.89 806.00,240.00 806.00,246.40 808.22,246.84 809.00,247.40 809.56,248.18 809.89,249.18">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="D4" type="traffic_light" x="810.00" y="320.00" incLanes="D3D4_0 D3D4_1 C4D4_0 C4D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_3_0 :D4_3_1 :D4_5_0" shape="810.00,324.00 816.40,324.00 816.84,321.78 817.40,321.00 818.18,320.44 819.18,320.11 820.40,320.00 820.40,313.60 818.18,313.16 817.40,312.60 816.84,311.82 816.51,310.82 816.40,309.60 810.00,309.60 809.56,311.82 809.00,312.60 808.22,313.16 807.22,313.49 806.00,313.60 806.00,320.00 808.22,320.44 809.00,321.00 809.56,321.78 809.89,322.78">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="D5" type="traffic_light" x="810.00" y="400.00" incLanes="E5D5_0 E5D5_1 D4D5_0 D4D5_1" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_3_0 :D5_3_1 :D5_5_0" shape="810.00,410.40 816.40,410.40 816.84,408.18 817.40,407.40 818.18,406.84 819.18,406.51 820.40,406.40 820.40,400.00 818.18,399.56 817.40,399.00 816.84,398.22 816.51,397.22 816.40,396.00 810.00,396.00 809.56,398.22 809.00,399.00 808.22,399.56 807.22,399.89 806.00,400.00 806.00,406.40 808.22,406.84 809.00,407.40 809.56,408.18 809.89,409.18">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="D6" type="traffic_light" x="810.00" y="480.00" incLanes="D5D6_0 D5D6_1 C6D6_0 C6D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_1_1 :D6_3_0 :D6_3_1 :D6_5_0" shape="810.00,484.00 816.40,484.00 816.84,481.78 817.40,481.00 818.18,480.44 819.18,480.11 820.40,480.00 820.40,473.60 818.18,473.16 817.40,472.60 816.84,471.82 816.51,470.82 816.40,469.60 810.00,469.60 809.56,471.82 809.00,472.60 808.22,473.16 807.22,473.49 806.00,473.60 806.00,480.00 808.22,480.44 809.00,481.00 809.56,481.78 809.89,482.78">
        <request index="0" response="000000" foes="011000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="111000" cont="0"/>
        <request index="3" response="000111" foes="000111" cont="0"/>
        <request index="4" response="000111" foes="000111" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="0"/>
    </junction>
    <junction id="D7" type="traffic_light" x="810.00" y="560.00" incLanes="E7D7_0 E7D7_1 D6D7_0 D6D7_1 C7D7_0 C7D7_1" intLanes=":D7_0_0 :D7_0_1 :D7_2_0 :D7_2_1 :D7_4_0 :D7_5_0 :D7_5_1" shape="820.40,566.40 820.40,553.60 818.18,553.16 817.40,552.60 816.84,551.82 816.51,550.82 816.40,549.60 810.00,549.60 809.56,551.82 809.00,552.60 808.22,553.16 807.22,553.49 806.00,553.60 806.00,566.40">
        <request index="0" response="0000000" foes="0010000" cont="0"/>
        <request index="1" response="0000000" foes="0010000" cont="0"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1100000" foes="1100000" cont="0"/>
        <request index="4" response="1100011" foes="1100011" cont="0"/>
        <request index="5" response="0000000" foes="0011100" cont="0"/>
        <request index="6" response="0000000" foes="0011100" cont="0"/>
    </junction>
    <junction id="E0" type="traffic_light" x="1080.00" y="0.00" incLanes="E1E0_0 E1E0_1 D0E0_0 D0E0_1" intLanes=":E0_0_0 :E0_0_1 :E0_2_0 :E0_2_1" shape="1073.60,6.40 1086.40,6.40 1086.04,2.49 1084.98,-0.71 1083.20,-3.20 1080.71,-4.98 1077.51,-6.04 1073.60,-6.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="E1" type="traffic_light" x="1080.00" y="80.00" incLanes="E2E1_0 E2E1_1 E0E1_0 E0E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_3_0 :E1_3_1 :E1_6_0" shape="1073.60,90.40 1086.40,90.40 1086.40,76.00 1073.60,76.00 1073.16,78.22 1072.60,79.00 1071.82,79.56 1070.82,79.89 1069.60,80.00 1069.60,86.40 1071.82,86.84 1072.60,87.40 1073.16,88.18 1073.49,89.18">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="1"/>
    </junction>
    <junction id="E2" type="traffic_light" x="1080.00" y="160.00" incLanes="E3E2_0 E3E2_1 E1E2_0 E1E2_1 D2E2_0 D2E2_1" intLanes=":E2_0_0 :E2_0_1 :E2_2_0 :E2_2_1 :E2_4_0 :E2_4_1 :E2_6_0" shape="1073.60,164.00 1086.40,164.00 1086.40,149.60 1073.60,149.60 1073.16,151.82 1072.60,152.60 1071.82,153.16 1070.82,153.49 1069.60,153.60 1069.60,160.00 1071.82,160.44 1072.60,161.00 1073.16,161.78 1073.49,162.78">
        <request index="0" response="0000000" foes="1110000" cont="0"/>
        <request index="1" response="0000000" foes="1110000" cont="0"/>
        <request index="2" response="0000000" foes="1000000" cont="0"/>
        <request index="3" response="0000000" foes="1000000" cont="0"/>
        <request index="4" response="0000011" foes="0000011" cont="0"/>
        <request index="5" response="0000011" foes="0000011" cont="0"/>
        <request index="6" response="0001111" foes="0001111" cont="0"/>
    </junction>
    <junction id="E3" type="traffic_light" x="1080.00" y="240.00" incLanes="E4E3_0 E4E3_1 E2E3_0 E2E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_3_0 :E3_3_1 :E3_6_0" shape="1073.60,250.40 1086.40,250.40 1086.40,236.00 1073.60,236.00 1073.16,238.22 1072.60,239.00 1071.82,239.56 1070.82,239.89 1069.60,240.00 1069.60,246.40 1071.82,246.84 1072.60,247.40 1073.16,248.18 1073.49,249.18">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="1"/>
    </junction>
    <junction id="E4" type="traffic_light" x="1080.00" y="320.00" incLanes="E5E4_0 E5E4_1 E3E4_0 E3E4_1 D4E4_0 D4E4_1" intLanes=":E4_0_0 :E4_0_1 :E4_2_0 :E4_2_1 :E4_4_0 :E4_4_1 :E4_6_0" shape="1073.60,324.00 1086.40,324.00 1086.40,309.60 1073.60,309.60 1073.16,311.82 1072.60,312.60 1071.82,313.16 1070.82,313.49 1069.60,313.60 1069.60,320.00 1071.82,320.44 1072.60,321.00 1073.16,321.78 1073.49,322.78">
        <request index="0" response="0000000" foes="1110000" cont="0"/>
        <request index="1" response="0000000" foes="1110000" cont="0"/>
        <request index="2" response="0000000" foes="1000000" cont="0"/>
        <request index="3" response="0000000" foes="1000000" cont="0"/>
        <request index="4" response="0000011" foes="0000011" cont="0"/>
        <request index="5" response="0000011" foes="0000011" cont="0"/>
        <request index="6" response="0001111" foes="0001111" cont="0"/>
    </junction>
    <junction id="E5" type="traffic_light" x="1080.00" y="400.00" incLanes="E6E5_0 E6E5_1 E4E5_0 E4E5_1" intLanes=":E5_0_0 :E5_1_0 :E5_1_1 :E5_3_0 :E5_3_1 :E5_6_0" shape="1073.60,410.40 1086.40,410.40 1086.40,396.00 1073.60,396.00 1073.16,398.22 1072.60,399.00 1071.82,399.56 1070.82,399.89 1069.60,400.00 1069.60,406.40 1071.82,406.84 1072.60,407.40 1073.16,408.18 1073.49,409.18">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000110" foes="000110" cont="1"/>
    </junction>
    <junction id="E6" type="traffic_light" x="1080.00" y="480.00" incLanes="E7E6_0 E7E6_1 E5E6_0 E5E6_1 D6E6_0 D6E6_1" intLanes=":E6_0_0 :E6_0_1 :E6_2_0 :E6_2_1 :E6_4_0 :E6_4_1 :E6_6_0" shape="1073.60,484.00 1086.40,484.00 1086.40,469.60 1073.60,469.60 1073.16,471.82 1072.60,472.60 1071.82,473.16 1070.82,473.49 1069.60,473.60 1069.60,480.00 1071.82,480.44 1072.60,481.00 1073.16,481.78 1073.49,482.78">
        <request index="0" response="0000000" foes="1110000" cont="0"/>
        <request index="1" response="0000000" foes="1110000" cont="0"/>
        <request index="2" response="0000000" foes="1000000" cont="0"/>
        <request index="3" response="0000000" foes="1000000" cont="0"/>
        <request index="4" response="0000011" foes="0000011" cont="0"/>
        <request index="5" response="0000011" foes="0000011" cont="0"/>
        <request index="6" response="0001111" foes="0001111" cont="0"/>
    </junction>
    <junction id="E7" type="traffic_light" x="1080.00" y="560.00" incLanes="E6E7_0 E6E7_1 D7E7_0 D7E7_1" intLanes=":E7_0_0 :E7_0_1 :E7_2_0 :E7_2_1" shape="1086.40,553.60 1073.60,553.60 1073.60,566.40 1077.51,566.04 1080.71,564.98 1083.20,563.20 1084.98,560.71 1086.04,557.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":A2_6_0" type="internal" x="-0.91" y="161.73" incLanes=":A2_2_0 A1A2_0 A1A2_1" intLanes=":A2_4_0 :A2_4_1"/>
    <junction id=":A4_6_0" type="internal" x="-0.91" y="321.73" incLanes=":A4_2_0 A3A4_0 A3A4_1" intLanes=":A4_4_0 :A4_4_1"/>
    <junction id=":A6_6_0" type="internal" x="-0.91" y="481.73" incLanes=":A6_2_0 A5A6_0 A5A6_1" intLanes=":A6_4_0 :A6_4_1"/>
    <junction id=":B0_6_0" type="internal" x="268.27" y="-0.91" incLanes=":B0_5_0 C0B0_0 C0B0_1" intLanes=":B0_1_0 :B0_1_1"/>
    <junction id=":C7_6_0" type="internal" x="541.73" y="560.91" incLanes=":C7_2_0 B7C7_0 B7C7_1" intLanes=":C7_4_0 :C7_4_1"/>
    <junction id=":D0_6_0" type="internal" x="808.27" y="-0.91" incLanes=":D0_5_0 E0D0_0 E0D0_1" intLanes=":D0_1_0 :D0_1_1"/>
    <junction id=":E1_6_0" type="internal" x="1080.91" y="78.27" incLanes=":E1_5_0 E2E1_0 E2E1_1" intLanes=":E1_1_0 :E1_1_1"/>
    <junction id=":E3_6_0" type="internal" x="1080.91" y="238.27" incLanes=":E3_5_0 E4E3_0 E4E3_1" intLanes=":E3_1_0 :E3_1_1"/>
    <junction id=":E5_6_0" type="internal" x="1080.91" y="398.27" incLanes=":E5_5_0 E6E5_0 E6E5_1" intLanes=":E5_1_0 :E5_1_1"/>

    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_5_1" tl="A1" linkIndex="6" dir="s" state="O"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_3_0" tl="B0" linkIndex="3" dir="s" state="O"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_3_1" tl="B0" linkIndex="4" dir="s" state="O"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_5_0" tl="B0" linkIndex="5" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="l" state="O"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" tl="A0" linkIndex="1" dir="l" state="O"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_4_0" tl="A2" linkIndex="4" dir="s" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_4_1" tl="A2" linkIndex="5" dir="s" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="s" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_5_0" tl="A3" linkIndex="5" dir="s" state="O"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_5_1" tl="A3" linkIndex="6" dir="s" state="O"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_3_0" tl="B2" linkIndex="3" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_1" tl="B2" linkIndex="4" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="s" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" tl="A2" linkIndex="1" dir="s" state="O"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_3_0" tl="A4" linkIndex="3" dir="r" state="O"/>
    <connection from="A3A4" to="A4A5" fromLane="0" toLane="0" via=":A4_4_0" tl="A4" linkIndex="4" dir="s" state="O"/>
    <connection from="A3A4" to="A4A5" fromLane="1" toLane="1" via=":A4_4_1" tl="A4" linkIndex="5" dir="s" state="O"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="s" state="O"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_1" tl="A3" linkIndex="1" dir="s" state="O"/>
    <connection from="A4A5" to="A5A6" fromLane="0" toLane="0" via=":A5_5_0" tl="A5" linkIndex="5" dir="s" state="O"/>
    <connection from="A4A5" to="A5A6" fromLane="1" toLane="1" via=":A5_5_1" tl="A5" linkIndex="6" dir="s" state="O"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_3_0" tl="B4" linkIndex="3" dir="s" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_3_1" tl="B4" linkIndex="4" dir="s" state="o"/>
    <connection from="A4B4" to="B4B5" fromLane="1" toLane="1" via=":B4_5_0" tl="B4" linkIndex="5" dir="l" state="o"/>
    <connection from="A5A4" to="A4A3" fromLane="0" toLane="0" via=":A4_0_0" tl="A4" linkIndex="0" dir="s" state="O"/>
    <connection from="A5A4" to="A4A3" fromLane="1" toLane="1" via=":A4_0_1" tl="A4" linkIndex="1" dir="s" state="O"/>
    <connection from="A5A4" to="A4B4" fromLane="1" toLane="1" via=":A4_2_0" tl="A4" linkIndex="2" dir="l" state="o"/>
    <connection from="A5A6" to="A6B6" fromLane="0" toLane="0" via=":A6_3_0" tl="A6" linkIndex="3" dir="r" state="O"/>
    <connection from="A5A6" to="A6A7" fromLane="0" toLane="0" via=":A6_4_0" tl="A6" linkIndex="4" dir="s" state="O"/>
    <connection from="A5A6" to="A6A7" fromLane="1" toLane="1" via=":A6_4_1" tl="A6" linkIndex="5" dir="s" state="O"/>
    <connection from="A6A5" to="A5A4" fromLane="0" toLane="0" via=":A5_0_0" tl="A5" linkIndex="0" dir="s" state="O"/>
    <connection from="A6A5" to="A5A4" fromLane="1" toLane="1" via=":A5_0_1" tl="A5" linkIndex="1" dir="s" state="O"/>
    <connection from="A6A7" to="A7B7" fromLane="0" toLane="0" via=":A7_2_0" tl="A7" linkIndex="2" dir="r" state="O"/>
    <connection from="A6A7" to="A7B7" fromLane="1" toLane="1" via=":A7_2_1" tl="A7" linkIndex="3" dir="r" state="O"/>
    <connection from="A6B6" to="B6C6" fromLane="0" toLane="0" via=":B6_3_0" tl="B6" linkIndex="3" dir="s" state="o"/>
    <connection from="A6B6" to="B6C6" fromLane="1" toLane="1" via=":B6_3_1" tl="B6" linkIndex="4" dir="s" state="o"/>
    <connection from="A6B6" to="B6B7" fromLane="1" toLane="1" via=":B6_5_0" tl="B6" linkIndex="5" dir="l" state="o"/>
    <connection from="A7A6" to="A6A5" fromLane="0" toLane="0" via=":A6_0_0" tl="A6" linkIndex="0" dir="s" state="O"/>
    <connection from="A7A6" to="A6A5" fromLane="1" toLane="1" via=":A6_0_1" tl="A6" linkIndex="1" dir="s" state="O"/>
    <connection from="A7A6" to="A6B6" fromLane="1" toLane="1" via=":A6_2_0" tl="A6" linkIndex="2" dir="l" state="o"/>
    <connection from="A7B7" to="B7C7" fromLane="0" toLane="0" via=":B7_5_0" tl="B7" linkIndex="5" dir="s" state="O"/>
    <connection from="A7B7" to="B7C7" fromLane="1" toLane="1" via=":B7_5_1" tl="B7" linkIndex="6" dir="s" state="O"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" tl="A0" linkIndex="2" dir="r" state="O"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" tl="A0" linkIndex="3" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" tl="B1" linkIndex="3" dir="s" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_3_1" tl="B1" linkIndex="4" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_5_0" tl="C0" linkIndex="5" dir="s" state="O"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_5_1" tl="C0" linkIndex="6" dir="s" state="O"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="r" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_2_1" tl="A1" linkIndex="3" dir="r" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="s" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_3_0" tl="B3" linkIndex="3" dir="s" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_3_1" tl="B3" linkIndex="4" dir="s" state="o"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_0" tl="B3" linkIndex="5" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_3_0" tl="C2" linkIndex="3" dir="r" state="O"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="s" state="O"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_4_1" tl="C2" linkIndex="5" dir="s" state="O"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_2_0" tl="A3" linkIndex="2" dir="r" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="1" toLane="1" via=":A3_2_1" tl="A3" linkIndex="3" dir="r" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_4_0" tl="A3" linkIndex="4" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_1_0" tl="B4" linkIndex="1" dir="s" state="O"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_1_1" tl="B4" linkIndex="2" dir="s" state="O"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_3_0" tl="B5" linkIndex="3" dir="s" state="o"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1" via=":B5_3_1" tl="B5" linkIndex="4" dir="s" state="o"/>
    <connection from="B4B5" to="B5A5" fromLane="1" toLane="1" via=":B5_5_0" tl="B5" linkIndex="5" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_3_0" tl="C4" linkIndex="3" dir="r" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="s" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_4_1" tl="C4" linkIndex="5" dir="s" state="O"/>
    <connection from="B5A5" to="A5A6" fromLane="0" toLane="0" via=":A5_2_0" tl="A5" linkIndex="2" dir="r" state="o"/>
    <connection from="B5A5" to="A5A6" fromLane="1" toLane="1" via=":A5_2_1" tl="A5" linkIndex="3" dir="r" state="o"/>
    <connection from="B5A5" to="A5A4" fromLane="1" toLane="1" via=":A5_4_0" tl="A5" linkIndex="4" dir="l" state="o"/>
    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0" via=":B6_0_0" tl="B6" linkIndex="0" dir="r" state="O"/>
    <connection from="B5B6" to="B6B7" fromLane="0" toLane="0" via=":B6_1_0" tl="B6" linkIndex="1" dir="s" state="O"/>
    <connection from="B5B6" to="B6B7" fromLane="1" toLane="1" via=":B6_1_1" tl="B6" linkIndex="2" dir="s" state="O"/>
    <connection from="B6B7" to="B7C7" fromLane="0" toLane="0" via=":B7_2_0" tl="B7" linkIndex="2" dir="r" state="o"/>
    <connection from="B6B7" to="B7C7" fromLane="1" toLane="1" via=":B7_2_1" tl="B7" linkIndex="3" dir="r" state="o"/>
    <connection from="B6B7" to="B7A7" fromLane="1" toLane="1" via=":B7_4_0" tl="B7" linkIndex="4" dir="l" state="o"/>
    <connection from="B6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_3_0" tl="C6" linkIndex="3" dir="r" state="O"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_4_0" tl="C6" linkIndex="4" dir="s" state="O"/>
    <connection from="B6C6" to="C6D6" fromLane="1" toLane="1" via=":C6_4_1" tl="C6" linkIndex="5" dir="s" state="O"/>
    <connection from="B7A7" to="A7A6" fromLane="0" toLane="0" via=":A7_0_0" tl="A7" linkIndex="0" dir="l" state="O"/>
    <connection from="B7A7" to="A7A6" fromLane="1" toLane="1" via=":A7_0_1" tl="A7" linkIndex="1" dir="l" state="O"/>
    <connection from="B7C7" to="C7C6" fromLane="0" toLane="0" via=":C7_3_0" tl="C7" linkIndex="3" dir="r" state="O"/>
    <connection from="B7C7" to="C7D7" fromLane="0" toLane="0" via=":C7_4_0" tl="C7" linkIndex="4" dir="s" state="O"/>
    <connection from="B7C7" to="C7D7" fromLane="1" toLane="1" via=":C7_4_1" tl="C7" linkIndex="5" dir="s" state="O"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="O"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_1_1" tl="B0" linkIndex="2" dir="s" state="O"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_3_0" tl="D0" linkIndex="3" dir="s" state="O"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_3_1" tl="D0" linkIndex="4" dir="s" state="O"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_5_0" tl="D0" linkIndex="5" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_1" tl="C0" linkIndex="1" dir="r" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_2_0" tl="C0" linkIndex="2" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_3_0" tl="D2" linkIndex="3" dir="s" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_3_1" tl="D2" linkIndex="4" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_5_0" tl="D2" linkIndex="5" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="O"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_1_1" tl="B3" linkIndex="2" dir="s" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="s" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_0_1" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_2_0" tl="C2" linkIndex="2" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="O"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_1" tl="C3" linkIndex="2" dir="s" state="O"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_3_0" tl="D4" linkIndex="3" dir="s" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_3_1" tl="D4" linkIndex="4" dir="s" state="o"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_5_0" tl="D4" linkIndex="5" dir="l" state="o"/>
    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="O"/>
    <connection from="C5B5" to="B5A5" fromLane="0" toLane="0" via=":B5_1_0" tl="B5" linkIndex="1" dir="s" state="O"/>
    <connection from="C5B5" to="B5A5" fromLane="1" toLane="1" via=":B5_1_1" tl="B5" linkIndex="2" dir="s" state="O"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="s" state="o"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_0_1" tl="C4" linkIndex="1" dir="s" state="o"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1" via=":C4_2_0" tl="C4" linkIndex="2" dir="l" state="o"/>
    <connection from="C6C5" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="O"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_1_0" tl="C5" linkIndex="1" dir="s" state="O"/>
    <connection from="C6C5" to="C5C4" fromLane="1" toLane="1" via=":C5_1_1" tl="C5" linkIndex="2" dir="s" state="O"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="0" via=":D6_3_0" tl="D6" linkIndex="3" dir="s" state="o"/>
    <connection from="C6D6" to="D6E6" fromLane="1" toLane="1" via=":D6_3_1" tl="D6" linkIndex="4" dir="s" state="o"/>
    <connection from="C6D6" to="D6D7" fromLane="1" toLane="1" via=":D6_5_0" tl="D6" linkIndex="5" dir="l" state="o"/>
    <connection from="C7B7" to="B7A7" fromLane="0" toLane="0" via=":B7_0_0" tl="B7" linkIndex="0" dir="s" state="O"/>
    <connection from="C7B7" to="B7A7" fromLane="1" toLane="1" via=":B7_0_1" tl="B7" linkIndex="1" dir="s" state="O"/>
    <connection from="C7C6" to="C6C5" fromLane="0" toLane="0" via=":C6_0_0" tl="C6" linkIndex="0" dir="s" state="o"/>
    <connection from="C7C6" to="C6C5" fromLane="1" toLane="1" via=":C6_0_1" tl="C6" linkIndex="1" dir="s" state="o"/>
    <connection from="C7C6" to="C6D6" fromLane="1" toLane="1" via=":C6_2_0" tl="C6" linkIndex="2" dir="l" state="o"/>
    <connection from="C7D7" to="D7E7" fromLane="0" toLane="0" via=":D7_5_0" tl="D7" linkIndex="5" dir="s" state="O"/>
    <connection from="C7D7" to="D7E7" fromLane="1" toLane="1" via=":D7_5_1" tl="D7" linkIndex="6" dir="s" state="O"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_3_0" tl="C0" linkIndex="3" dir="s" state="O"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_3_1" tl="C0" linkIndex="4" dir="s" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_3_0" tl="D1" linkIndex="3" dir="s" state="o"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_3_1" tl="D1" linkIndex="4" dir="s" state="o"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_5_0" tl="D1" linkIndex="5" dir="l" state="o"/>
    <connection from="D0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_2_0" tl="E0" linkIndex="2" dir="l" state="O"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_2_1" tl="E0" linkIndex="3" dir="l" state="O"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_3_0" tl="C1" linkIndex="3" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_3_1" tl="C1" linkIndex="4" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="l" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_1_1" tl="D2" linkIndex="2" dir="s" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_3_0" tl="D3" linkIndex="3" dir="s" state="o"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_3_1" tl="D3" linkIndex="4" dir="s" state="o"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_5_0" tl="D3" linkIndex="5" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_4_0" tl="E2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_4_1" tl="E2" linkIndex="5" dir="r" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_6_0" tl="E2" linkIndex="6" dir="l" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_3_0" tl="C3" linkIndex="3" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_3_1" tl="C3" linkIndex="4" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_5_0" tl="C3" linkIndex="5" dir="l" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_1_0" tl="D4" linkIndex="1" dir="s" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_1_1" tl="D4" linkIndex="2" dir="s" state="O"/>
    <connection from="D4D5" to="D5D6" fromLane="0" toLane="0" via=":D5_3_0" tl="D5" linkIndex="3" dir="s" state="o"/>
    <connection from="D4D5" to="D5D6" fromLane="1" toLane="1" via=":D5_3_1" tl="D5" linkIndex="4" dir="s" state="o"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1" via=":D5_5_0" tl="D5" linkIndex="5" dir="l" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_4_0" tl="E4" linkIndex="4" dir="r" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_4_1" tl="E4" linkIndex="5" dir="r" state="o"/>
    <connection from="D4E4" to="E4E5" fromLane="1" toLane="1" via=":E4_6_0" tl="E4" linkIndex="6" dir="l" state="o"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_3_0" tl="C5" linkIndex="3" dir="s" state="o"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_3_1" tl="C5" linkIndex="4" dir="s" state="o"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_5_0" tl="C5" linkIndex="5" dir="l" state="o"/>
    <connection from="D5D6" to="D6E6" fromLane="0" toLane="0" via=":D6_0_0" tl="D6" linkIndex="0" dir="r" state="O"/>
    <connection from="D5D6" to="D6D7" fromLane="0" toLane="0" via=":D6_1_0" tl="D6" linkIndex="1" dir="s" state="O"/>
    <connection from="D5D6" to="D6D7" fromLane="1" toLane="1" via=":D6_1_1" tl="D6" linkIndex="2" dir="s" state="O"/>
    <connection from="D6D7" to="D7E7" fromLane="0" toLane="0" via=":D7_2_0" tl="D7" linkIndex="2" dir="r" state="o"/>
    <connection from="D6D7" to="D7E7" fromLane="1" toLane="1" via=":D7_2_1" tl="D7" linkIndex="3" dir="r" state="o"/>
    <connection from="D6D7" to="D7C7" fromLane="1" toLane="1" via=":D7_4_0" tl="D7" linkIndex="4" dir="l" state="o"/>
    <connection from="D6E6" to="E6E5" fromLane="0" toLane="0" via=":E6_4_0" tl="E6" linkIndex="4" dir="r" state="o"/>
    <connection from="D6E6" to="E6E5" fromLane="1" toLane="1" via=":E6_4_1" tl="E6" linkIndex="5" dir="r" state="o"/>
    <connection from="D6E6" to="E6E7" fromLane="1" toLane="1" via=":E6_6_0" tl="E6" linkIndex="6" dir="l" state="o"/>
    <connection from="D7C7" to="C7B7" fromLane="0" toLane="0" via=":C7_0_0" tl="C7" linkIndex="0" dir="s" state="O"/>
    <connection from="D7C7" to="C7B7" fromLane="1" toLane="1" via=":C7_0_1" tl="C7" linkIndex="1" dir="s" state="O"/>
    <connection from="D7C7" to="C7C6" fromLane="1" toLane="1" via=":C7_2_0" tl="C7" linkIndex="2" dir="l" state="o"/>
    <connection from="D7E7" to="E7E6" fromLane="0" toLane="0" via=":E7_2_0" tl="E7" linkIndex="2" dir="r" state="O"/>
    <connection from="D7E7" to="E7E6" fromLane="1" toLane="1" via=":E7_2_1" tl="E7" linkIndex="3" dir="r" state="O"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="O"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="O"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_1_1" tl="D0" linkIndex="2" dir="s" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_3_0" tl="E1" linkIndex="3" dir="s" state="O"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_3_1" tl="E1" linkIndex="4" dir="s" state="O"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="1" via=":E1_5_0" tl="E1" linkIndex="5" dir="l" state="o"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="O"/>
    <connection from="E1E0" to="E0D0" fromLane="1" toLane="1" via=":E0_0_1" tl="E0" linkIndex="1" dir="r" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_2_0" tl="E2" linkIndex="2" dir="s" state="O"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_2_1" tl="E2" linkIndex="3" dir="s" state="O"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="O"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_1" tl="E1" linkIndex="2" dir="s" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_3_0" tl="E3" linkIndex="3" dir="s" state="O"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_3_1" tl="E3" linkIndex="4" dir="s" state="O"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_5_0" tl="E3" linkIndex="5" dir="l" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="O"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="O"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_1_1" tl="D3" linkIndex="2" dir="s" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_0_0" tl="E2" linkIndex="0" dir="s" state="O"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_0_1" tl="E2" linkIndex="1" dir="s" state="O"/>
    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0" via=":E4_2_0" tl="E4" linkIndex="2" dir="s" state="O"/>
    <connection from="E3E4" to="E4E5" fromLane="1" toLane="1" via=":E4_2_1" tl="E4" linkIndex="3" dir="s" state="O"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="O"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_1" tl="E3" linkIndex="2" dir="s" state="O"/>
    <connection from="E4E5" to="E5E6" fromLane="0" toLane="0" via=":E5_3_0" tl="E5" linkIndex="3" dir="s" state="O"/>
    <connection from="E4E5" to="E5E6" fromLane="1" toLane="1" via=":E5_3_1" tl="E5" linkIndex="4" dir="s" state="O"/>
    <connection from="E4E5" to="E5D5" fromLane="1" toLane="1" via=":E5_5_0" tl="E5" linkIndex="5" dir="l" state="o"/>
    <connection from="E5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_0_0" tl="D5" linkIndex="0" dir="r" state="O"/>
    <connection from="E5D5" to="D5C5" fromLane="0" toLane="0" via=":D5_1_0" tl="D5" linkIndex="1" dir="s" state="O"/>
    <connection from="E5D5" to="D5C5" fromLane="1" toLane="1" via=":D5_1_1" tl="D5" linkIndex="2" dir="s" state="O"/>
    <connection from="E5E4" to="E4E3" fromLane="0" toLane="0" via=":E4_0_0" tl="E4" linkIndex="0" dir="s" state="O"/>
    <connection from="E5E4" to="E4E3" fromLane="1" toLane="1" via=":E4_0_1" tl="E4" linkIndex="1" dir="s" state="O"/>
    <connection from="E5E6" to="E6E7" fromLane="0" toLane="0" via=":E6_2_0" tl="E6" linkIndex="2" dir="s" state="O"/>
    <connection from="E5E6" to="E6E7" fromLane="1" toLane="1" via=":E6_2_1" tl="E6" linkIndex="3" dir="s" state="O"/>
    <connection from="E6E5" to="E5D5" fromLane="0" toLane="0" via=":E5_0_0" tl="E5" linkIndex="0" dir="r" state="O"/>
    <connection from="E6E5" to="E5E4" fromLane="0" toLane="0" via=":E5_1_0" tl="E5" linkIndex="1" dir="s" state="O"/>
    <connection from="E6E5" to="E5E4" fromLane="1" toLane="1" via=":E5_1_1" tl="E5" linkIndex="2" dir="s" state="O"/>
    <connection from="E6E7" to="E7D7" fromLane="0" toLane="0" via=":E7_0_0" tl="E7" linkIndex="0" dir="l" state="O"/>
    <connection from="E6E7" to="E7D7" fromLane="1" toLane="1" via=":E7_0_1" tl="E7" linkIndex="1" dir="l" state="O"/>
    <connection from="E7D7" to="D7C7" fromLane="0" toLane="0" via=":D7_0_0" tl="D7" linkIndex="0" dir="s" state="O"/>
    <connection from="E7D7" to="D7C7" fromLane="1" toLane="1" via=":D7_0_1" tl="D7" linkIndex="1" dir="s" state="O"/>
    <connection from="E7E6" to="E6E5" fromLane="0" toLane="0" via=":E6_0_0" tl="E6" linkIndex="0" dir="s" state="O"/>
    <connection from="E7E6" to="E6E5" fromLane="1" toLane="1" via=":E6_0_1" tl="E6" linkIndex="1" dir="s" state="O"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_2" to="A1A2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_4" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="1" via=":A2_6_0" dir="l" state="m"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_2" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_2" to="A3A4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A3_4" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_5" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_5" to="A3A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_2" to="A4B4" fromLane="0" toLane="1" via=":A4_6_0" dir="l" state="m"/>
    <connection from=":A4_6" to="A4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_3" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_4" to="A4A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_4" to="A4A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_0" to="A5A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A5_2" to="A5A6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A5_2" to="A5A6" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A5_4" to="A5A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A5_5" to="A5A6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A5_5" to="A5A6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A6_0" to="A6A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_0" to="A6A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A6_2" to="A6B6" fromLane="0" toLane="1" via=":A6_6_0" dir="l" state="m"/>
    <connection from=":A6_6" to="A6B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A6_3" to="A6B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A6_4" to="A6A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A6_4" to="A6A7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A7_0" to="A7A6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A7_0" to="A7A6" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A7_2" to="A7B7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A7_2" to="A7B7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_1" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="1" via=":B0_6_0" dir="l" state="m"/>
    <connection from=":B0_6" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_3" to="B3B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_5" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_0" to="B5B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5A5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_1" to="B5A5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_3" to="B5B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_3" to="B5B6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B5_5" to="B5A5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_0" to="B6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_1" to="B6B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_1" to="B6B7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_3" to="B6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B6_3" to="B6C6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B6_5" to="B6B7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B7_0" to="B7A7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_0" to="B7A7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B7_2" to="B7C7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B7_2" to="B7C7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B7_4" to="B7A7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B7_5" to="B7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B7_5" to="B7C7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_3" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_3" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_0" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_4" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_4" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_3" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_5" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_0" to="C4C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_2" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_3" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_4" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_4" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_3" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_3" to="C5B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_5" to="C5C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_0" to="C6C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_0" to="C6C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C6_2" to="C6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_3" to="C6C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_4" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_4" to="C6D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_0" to="C7B7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_0" to="C7B7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C7_2" to="C7C6" fromLane="0" toLane="1" via=":C7_6_0" dir="l" state="m"/>
    <connection from=":C7_6" to="C7C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C7_3" to="C7C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C7_4" to="C7D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C7_4" to="C7D7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_1" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_3" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_3" to="D0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_5" to="D0D1" fromLane="0" toLane="1" via=":D0_6_0" dir="l" state="m"/>
    <connection from=":D0_6" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_5" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_0" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_1" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_3" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_3" to="D3D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_0" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_5" to="D4D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_0" to="D5D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_1" to="D5C5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_3" to="D5D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_3" to="D5D6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D5_5" to="D5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_0" to="D6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_1" to="D6D7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_1" to="D6D7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_3" to="D6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_3" to="D6E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D6_5" to="D6D7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D7_0" to="D7C7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_0" to="D7C7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D7_2" to="D7E7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D7_2" to="D7E7" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D7_4" to="D7C7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D7_5" to="D7E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D7_5" to="D7E7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E0_2" to="E0E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E0_2" to="E0E1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_3" to="E1E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="1" via=":E1_6_0" dir="l" state="m"/>
    <connection from=":E1_6" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_0" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_0" to="E2E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_2" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_2" to="E2E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_4" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_4" to="E2E1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E2_6" to="E2E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_3" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_3" to="E3E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="0" toLane="1" via=":E3_6_0" dir="l" state="m"/>
    <connection from=":E3_6" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_0" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_0" to="E4E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_2" to="E4E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_2" to="E4E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_4" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_4" to="E4E3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E4_6" to="E4E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E5_0" to="E5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E5_1" to="E5E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_1" to="E5E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_3" to="E5E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E5_3" to="E5E6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E5_5" to="E5D5" fromLane="0" toLane="1" via=":E5_6_0" dir="l" state="m"/>
    <connection from=":E5_6" to="E5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_0" to="E6E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_0" to="E6E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E6_2" to="E6E7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E6_2" to="E6E7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E6_4" to="E6E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E6_4" to="E6E5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":E6_6" to="E6E7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E7_0" to="E7D7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E7_0" to="E7D7" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":E7_2" to="E7E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E7_2" to="E7E6" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
