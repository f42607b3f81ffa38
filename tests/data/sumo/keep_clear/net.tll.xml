<additional>
    <!-- K: 20 s green, 3 s yellow, 57 s red -->
    <tlLogic id="K" type="static" programID="0" offset="0">
        <phase duration="20" state="G"/>
        <phase duration="3" state="y"/>
        <phase duration="57" state="r"/>
    </tlLogic>
</additional>
