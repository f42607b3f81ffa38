<additional>
    <!-- every link green ('G' = major) at the same time: the two turning streams and the
         through stream all enter XE with priority -->
    <tlLogic id="X" type="static" programID="allG" offset="0">
        <phase duration="1000" state="GGGGGGGGGGGGGGGG"/>
    </tlLogic>
</additional>
