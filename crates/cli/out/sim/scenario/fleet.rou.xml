<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="star-taxi" vClass="taxi" personCapacity="3" emissionClass="HBEFA3/PC_G_EU4" speedFactor="1">
        <param key="has.taxi.device" value="true"/>
        <param key="device.taxi.pickUpDuration" value="0"/>
        <param key="device.taxi.dropOffDuration" value="0"/>
    </vType>
    <vehicle id="taxi0" type="star-taxi" depart="28800.00" line="taxi"><route edges="A7A6"/></vehicle>
    <vehicle id="taxi1" type="star-taxi" depart="28800.00" line="taxi"><route edges="E3E2"/></vehicle>
    <vehicle id="taxi2" type="star-taxi" depart="28800.00" line="taxi"><route edges="C5B5"/></vehicle>
    <vehicle id="taxi3" type="star-taxi" depart="28800.00" line="taxi"><route edges="C6C5"/></vehicle>
</routes>
