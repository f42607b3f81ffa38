2<configuration>
    <intersection id="C" no="0" offset="0" cycletime="90" extension="3" gap="3">
        <phase duration="42" state="GGgrrrGGgrrr" min_green="25" max_green="42">
            <inductionLoop id="a0" lane="NC_0" pos="200" freq="1" file="x.xml"/>
        </phase>
        <phase duration="3" state="yyyrrryyyrrr" min_green="3" max_green="3"/>
        <phase duration="42" state="rrrGGgrrrGGg" min_green="20" max_green="42">
            <inductionLoop id="a1" lane="WC_0" pos="-5" freq="1" file="x.xml"/>
        </phase>
        <phase duration="3" state="rrryyyrrryyy" min_green="3" max_green="3"/>
    </intersection>
</configuration>
