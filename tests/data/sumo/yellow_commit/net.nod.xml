<nodes>
    <node id="c000A" x="0" y="0"/>
    <node id="c000J" x="500" y="0" type="traffic_light"/>
    <node id="c000B" x="700" y="0"/>
    <node id="c001A" x="0" y="10"/>
    <node id="c001J" x="500" y="10" type="traffic_light"/>
    <node id="c001B" x="700" y="10"/>
    <node id="c002A" x="0" y="20"/>
    <node id="c002J" x="500" y="20" type="traffic_light"/>
    <node id="c002B" x="700" y="20"/>
    <node id="c003A" x="0" y="30"/>
    <node id="c003J" x="500" y="30" type="traffic_light"/>
    <node id="c003B" x="700" y="30"/>
    <node id="c004A" x="0" y="40"/>
    <node id="c004J" x="500" y="40" type="traffic_light"/>
    <node id="c004B" x="700" y="40"/>
    <node id="c005A" x="0" y="50"/>
    <node id="c005J" x="500" y="50" type="traffic_light"/>
    <node id="c005B" x="700" y="50"/>
    <node id="c006A" x="0" y="60"/>
    <node id="c006J" x="500" y="60" type="traffic_light"/>
    <node id="c006B" x="700" y="60"/>
    <node id="c007A" x="0" y="70"/>
    <node id="c007J" x="500" y="70" type="traffic_light"/>
    <node id="c007B" x="700" y="70"/>
    <node id="c008A" x="0" y="80"/>
    <node id="c008J" x="500" y="80" type="traffic_light"/>
    <node id="c008B" x="700" y="80"/>
    <node id="c009A" x="0" y="90"/>
    <node id="c009J" x="500" y="90" type="traffic_light"/>
    <node id="c009B" x="700" y="90"/>
    <node id="c010A" x="0" y="100"/>
    <node id="c010J" x="500" y="100" type="traffic_light"/>
    <node id="c010B" x="700" y="100"/>
    <node id="c011A" x="0" y="110"/>
    <node id="c011J" x="500" y="110" type="traffic_light"/>
    <node id="c011B" x="700" y="110"/>
    <node id="c012A" x="0" y="120"/>
    <node id="c012J" x="500" y="120" type="traffic_light"/>
    <node id="c012B" x="700" y="120"/>
    <node id="c013A" x="0" y="130"/>
    <node id="c013J" x="500" y="130" type="traffic_light"/>
    <node id="c013B" x="700" y="130"/>
    <node id="c014A" x="0" y="140"/>
    <node id="c014J" x="500" y="140" type="traffic_light"/>
    <node id="c014B" x="700" y="140"/>
    <node id="c015A" x="0" y="150"/>
    <node id="c015J" x="500" y="150" type="traffic_light"/>
    <node id="c015B" x="700" y="150"/>
    <node id="c016A" x="0" y="160"/>
    <node id="c016J" x="500" y="160" type="traffic_light"/>
    <node id="c016B" x="700" y="160"/>
    <node id="c017A" x="0" y="170"/>
    <node id="c017J" x="500" y="170" type="traffic_light"/>
    <node id="c017B" x="700" y="170"/>
    <node id="c018A" x="0" y="180"/>
    <node id="c018J" x="500" y="180" type="traffic_light"/>
    <node id="c018B" x="700" y="180"/>
    <node id="c019A" x="0" y="190"/>
    <node id="c019J" x="500" y="190" type="traffic_light"/>
    <node id="c019B" x="700" y="190"/>
    <node id="c020A" x="0" y="200"/>
    <node id="c020J" x="500" y="200" type="traffic_light"/>
    <node id="c020B" x="700" y="200"/>
    <node id="c021A" x="0" y="210"/>
    <node id="c021J" x="500" y="210" type="traffic_light"/>
    <node id="c021B" x="700" y="210"/>
    <node id="c022A" x="0" y="220"/>
    <node id="c022J" x="500" y="220" type="traffic_light"/>
    <node id="c022B" x="700" y="220"/>
    <node id="c023A" x="0" y="230"/>
    <node id="c023J" x="500" y="230" type="traffic_light"/>
    <node id="c023B" x="700" y="230"/>
    <node id="c024A" x="0" y="240"/>
    <node id="c024J" x="500" y="240" type="traffic_light"/>
    <node id="c024B" x="700" y="240"/>
    <node id="c025A" x="0" y="250"/>
    <node id="c025J" x="500" y="250" type="traffic_light"/>
    <node id="c025B" x="700" y="250"/>
    <node id="c026A" x="0" y="260"/>
    <node id="c026J" x="500" y="260" type="traffic_light"/>
    <node id="c026B" x="700" y="260"/>
    <node id="c027A" x="0" y="270"/>
    <node id="c027J" x="500" y="270" type="traffic_light"/>
    <node id="c027B" x="700" y="270"/>
    <node id="c028A" x="0" y="280"/>
    <node id="c028J" x="500" y="280" type="traffic_light"/>
    <node id="c028B" x="700" y="280"/>
    <node id="c029A" x="0" y="290"/>
    <node id="c029J" x="500" y="290" type="traffic_light"/>
    <node id="c029B" x="700" y="290"/>
    <node id="c030A" x="0" y="300"/>
    <node id="c030J" x="500" y="300" type="traffic_light"/>
    <node id="c030B" x="700" y="300"/>
    <node id="c031A" x="0" y="310"/>
    <node id="c031J" x="500" y="310" type="traffic_light"/>
    <node id="c031B" x="700" y="310"/>
    <node id="c032A" x="0" y="320"/>
    <node id="c032J" x="500" y="320" type="traffic_light"/>
    <node id="c032B" x="700" y="320"/>
    <node id="c033A" x="0" y="330"/>
    <node id="c033J" x="500" y="330" type="traffic_light"/>
    <node id="c033B" x="700" y="330"/>
    <node id="c034A" x="0" y="340"/>
    <node id="c034J" x="500" y="340" type="traffic_light"/>
    <node id="c034B" x="700" y="340"/>
    <node id="c035A" x="0" y="350"/>
    <node id="c035J" x="500" y="350" type="traffic_light"/>
    <node id="c035B" x="700" y="350"/>
    <node id="c036A" x="0" y="360"/>
    <node id="c036J" x="500" y="360" type="traffic_light"/>
    <node id="c036B" x="700" y="360"/>
    <node id="c037A" x="0" y="370"/>
    <node id="c037J" x="500" y="370" type="traffic_light"/>
    <node id="c037B" x="700" y="370"/>
    <node id="c038A" x="0" y="380"/>
    <node id="c038J" x="500" y="380" type="traffic_light"/>
    <node id="c038B" x="700" y="380"/>
    <node id="c039A" x="0" y="390"/>
    <node id="c039J" x="500" y="390" type="traffic_light"/>
    <node id="c039B" x="700" y="390"/>
    <node id="c040A" x="0" y="400"/>
    <node id="c040J" x="500" y="400" type="traffic_light"/>
    <node id="c040B" x="700" y="400"/>
    <node id="c041A" x="0" y="410"/>
    <node id="c041J" x="500" y="410" type="traffic_light"/>
    <node id="c041B" x="700" y="410"/>
    <node id="c042A" x="0" y="420"/>
    <node id="c042J" x="500" y="420" type="traffic_light"/>
    <node id="c042B" x="700" y="420"/>
    <node id="c043A" x="0" y="430"/>
    <node id="c043J" x="500" y="430" type="traffic_light"/>
    <node id="c043B" x="700" y="430"/>
    <node id="c044A" x="0" y="440"/>
    <node id="c044J" x="500" y="440" type="traffic_light"/>
    <node id="c044B" x="700" y="440"/>
    <node id="c045A" x="0" y="450"/>
    <node id="c045J" x="500" y="450" type="traffic_light"/>
    <node id="c045B" x="700" y="450"/>
    <node id="c046A" x="0" y="460"/>
    <node id="c046J" x="500" y="460" type="traffic_light"/>
    <node id="c046B" x="700" y="460"/>
    <node id="c047A" x="0" y="470"/>
    <node id="c047J" x="500" y="470" type="traffic_light"/>
    <node id="c047B" x="700" y="470"/>
    <node id="c048A" x="0" y="480"/>
    <node id="c048J" x="500" y="480" type="traffic_light"/>
    <node id="c048B" x="700" y="480"/>
    <node id="c049A" x="0" y="490"/>
    <node id="c049J" x="500" y="490" type="traffic_light"/>
    <node id="c049B" x="700" y="490"/>
    <node id="c050A" x="0" y="500"/>
    <node id="c050J" x="500" y="500" type="traffic_light"/>
    <node id="c050B" x="700" y="500"/>
    <node id="c051A" x="0" y="510"/>
    <node id="c051J" x="500" y="510" type="traffic_light"/>
    <node id="c051B" x="700" y="510"/>
    <node id="c052A" x="0" y="520"/>
    <node id="c052J" x="500" y="520" type="traffic_light"/>
    <node id="c052B" x="700" y="520"/>
    <node id="c053A" x="0" y="530"/>
    <node id="c053J" x="500" y="530" type="traffic_light"/>
    <node id="c053B" x="700" y="530"/>
    <node id="c054A" x="0" y="540"/>
    <node id="c054J" x="500" y="540" type="traffic_light"/>
    <node id="c054B" x="700" y="540"/>
    <node id="c055A" x="0" y="550"/>
    <node id="c055J" x="500" y="550" type="traffic_light"/>
    <node id="c055B" x="700" y="550"/>
    <node id="c056A" x="0" y="560"/>
    <node id="c056J" x="500" y="560" type="traffic_light"/>
    <node id="c056B" x="700" y="560"/>
    <node id="c057A" x="0" y="570"/>
    <node id="c057J" x="500" y="570" type="traffic_light"/>
    <node id="c057B" x="700" y="570"/>
    <node id="c058A" x="0" y="580"/>
    <node id="c058J" x="500" y="580" type="traffic_light"/>
    <node id="c058B" x="700" y="580"/>
    <node id="c059A" x="0" y="590"/>
    <node id="c059J" x="500" y="590" type="traffic_light"/>
    <node id="c059B" x="700" y="590"/>
    <node id="c060A" x="0" y="600"/>
    <node id="c060J" x="500" y="600" type="traffic_light"/>
    <node id="c060B" x="700" y="600"/>
    <node id="c061A" x="0" y="610"/>
    <node id="c061J" x="500" y="610" type="traffic_light"/>
    <node id="c061B" x="700" y="610"/>
    <node id="c062A" x="0" y="620"/>
    <node id="c062J" x="500" y="620" type="traffic_light"/>
    <node id="c062B" x="700" y="620"/>
    <node id="c063A" x="0" y="630"/>
    <node id="c063J" x="500" y="630" type="traffic_light"/>
    <node id="c063B" x="700" y="630"/>
    <node id="c064A" x="0" y="640"/>
    <node id="c064J" x="500" y="640" type="traffic_light"/>
    <node id="c064B" x="700" y="640"/>
    <node id="c065A" x="0" y="650"/>
    <node id="c065J" x="500" y="650" type="traffic_light"/>
    <node id="c065B" x="700" y="650"/>
    <node id="c066A" x="0" y="660"/>
    <node id="c066J" x="500" y="660" type="traffic_light"/>
    <node id="c066B" x="700" y="660"/>
    <node id="c067A" x="0" y="670"/>
    <node id="c067J" x="500" y="670" type="traffic_light"/>
    <node id="c067B" x="700" y="670"/>
    <node id="c068A" x="0" y="680"/>
    <node id="c068J" x="500" y="680" type="traffic_light"/>
    <node id="c068B" x="700" y="680"/>
    <node id="c069A" x="0" y="690"/>
    <node id="c069J" x="500" y="690" type="traffic_light"/>
    <node id="c069B" x="700" y="690"/>
    <node id="c070A" x="0" y="700"/>
    <node id="c070J" x="500" y="700" type="traffic_light"/>
    <node id="c070B" x="700" y="700"/>
    <node id="c071A" x="0" y="710"/>
    <node id="c071J" x="500" y="710" type="traffic_light"/>
    <node id="c071B" x="700" y="710"/>
    <node id="c072A" x="0" y="720"/>
    <node id="c072J" x="500" y="720" type="traffic_light"/>
    <node id="c072B" x="700" y="720"/>
    <node id="c073A" x="0" y="730"/>
    <node id="c073J" x="500" y="730" type="traffic_light"/>
    <node id="c073B" x="700" y="730"/>
    <node id="c074A" x="0" y="740"/>
    <node id="c074J" x="500" y="740" type="traffic_light"/>
    <node id="c074B" x="700" y="740"/>
    <node id="c075A" x="0" y="750"/>
    <node id="c075J" x="500" y="750" type="traffic_light"/>
    <node id="c075B" x="700" y="750"/>
    <node id="c076A" x="0" y="760"/>
    <node id="c076J" x="500" y="760" type="traffic_light"/>
    <node id="c076B" x="700" y="760"/>
    <node id="c077A" x="0" y="770"/>
    <node id="c077J" x="500" y="770" type="traffic_light"/>
    <node id="c077B" x="700" y="770"/>
    <node id="c078A" x="0" y="780"/>
    <node id="c078J" x="500" y="780" type="traffic_light"/>
    <node id="c078B" x="700" y="780"/>
    <node id="c079A" x="0" y="790"/>
    <node id="c079J" x="500" y="790" type="traffic_light"/>
    <node id="c079B" x="700" y="790"/>
    <node id="c080A" x="0" y="800"/>
    <node id="c080J" x="500" y="800" type="traffic_light"/>
    <node id="c080B" x="700" y="800"/>
    <node id="c081A" x="0" y="810"/>
    <node id="c081J" x="500" y="810" type="traffic_light"/>
    <node id="c081B" x="700" y="810"/>
    <node id="c082A" x="0" y="820"/>
    <node id="c082J" x="500" y="820" type="traffic_light"/>
    <node id="c082B" x="700" y="820"/>
    <node id="c083A" x="0" y="830"/>
    <node id="c083J" x="500" y="830" type="traffic_light"/>
    <node id="c083B" x="700" y="830"/>
    <node id="c084A" x="0" y="840"/>
    <node id="c084J" x="500" y="840" type="traffic_light"/>
    <node id="c084B" x="700" y="840"/>
    <node id="c085A" x="0" y="850"/>
    <node id="c085J" x="500" y="850" type="traffic_light"/>
    <node id="c085B" x="700" y="850"/>
    <node id="c086A" x="0" y="860"/>
    <node id="c086J" x="500" y="860" type="traffic_light"/>
    <node id="c086B" x="700" y="860"/>
    <node id="c087A" x="0" y="870"/>
    <node id="c087J" x="500" y="870" type="traffic_light"/>
    <node id="c087B" x="700" y="870"/>
    <node id="c088A" x="0" y="880"/>
    <node id="c088J" x="500" y="880" type="traffic_light"/>
    <node id="c088B" x="700" y="880"/>
    <node id="c089A" x="0" y="890"/>
    <node id="c089J" x="500" y="890" type="traffic_light"/>
    <node id="c089B" x="700" y="890"/>
    <node id="c090A" x="0" y="900"/>
    <node id="c090J" x="500" y="900" type="traffic_light"/>
    <node id="c090B" x="700" y="900"/>
    <node id="c091A" x="0" y="910"/>
    <node id="c091J" x="500" y="910" type="traffic_light"/>
    <node id="c091B" x="700" y="910"/>
    <node id="c092A" x="0" y="920"/>
    <node id="c092J" x="500" y="920" type="traffic_light"/>
    <node id="c092B" x="700" y="920"/>
    <node id="c093A" x="0" y="930"/>
    <node id="c093J" x="500" y="930" type="traffic_light"/>
    <node id="c093B" x="700" y="930"/>
    <node id="c094A" x="0" y="940"/>
    <node id="c094J" x="500" y="940" type="traffic_light"/>
    <node id="c094B" x="700" y="940"/>
    <node id="c095A" x="0" y="950"/>
    <node id="c095J" x="500" y="950" type="traffic_light"/>
    <node id="c095B" x="700" y="950"/>
    <node id="c096A" x="0" y="960"/>
    <node id="c096J" x="500" y="960" type="traffic_light"/>
    <node id="c096B" x="700" y="960"/>
    <node id="c097A" x="0" y="970"/>
    <node id="c097J" x="500" y="970" type="traffic_light"/>
    <node id="c097B" x="700" y="970"/>
    <node id="c098A" x="0" y="980"/>
    <node id="c098J" x="500" y="980" type="traffic_light"/>
    <node id="c098B" x="700" y="980"/>
    <node id="c099A" x="0" y="990"/>
    <node id="c099J" x="500" y="990" type="traffic_light"/>
    <node id="c099B" x="700" y="990"/>
    <node id="c100A" x="0" y="1000"/>
    <node id="c100J" x="500" y="1000" type="traffic_light"/>
    <node id="c100B" x="700" y="1000"/>
    <node id="c101A" x="0" y="1010"/>
    <node id="c101J" x="500" y="1010" type="traffic_light"/>
    <node id="c101B" x="700" y="1010"/>
    <node id="c102A" x="0" y="1020"/>
    <node id="c102J" x="500" y="1020" type="traffic_light"/>
    <node id="c102B" x="700" y="1020"/>
    <node id="c103A" x="0" y="1030"/>
    <node id="c103J" x="500" y="1030" type="traffic_light"/>
    <node id="c103B" x="700" y="1030"/>
    <node id="c104A" x="0" y="1040"/>
    <node id="c104J" x="500" y="1040" type="traffic_light"/>
    <node id="c104B" x="700" y="1040"/>
    <node id="c105A" x="0" y="1050"/>
    <node id="c105J" x="500" y="1050" type="traffic_light"/>
    <node id="c105B" x="700" y="1050"/>
    <node id="c106A" x="0" y="1060"/>
    <node id="c106J" x="500" y="1060" type="traffic_light"/>
    <node id="c106B" x="700" y="1060"/>
    <node id="c107A" x="0" y="1070"/>
    <node id="c107J" x="500" y="1070" type="traffic_light"/>
    <node id="c107B" x="700" y="1070"/>
    <node id="c108A" x="0" y="1080"/>
    <node id="c108J" x="500" y="1080" type="traffic_light"/>
    <node id="c108B" x="700" y="1080"/>
    <node id="c109A" x="0" y="1090"/>
    <node id="c109J" x="500" y="1090" type="traffic_light"/>
    <node id="c109B" x="700" y="1090"/>
    <node id="c110A" x="0" y="1100"/>
    <node id="c110J" x="500" y="1100" type="traffic_light"/>
    <node id="c110B" x="700" y="1100"/>
    <node id="c111A" x="0" y="1110"/>
    <node id="c111J" x="500" y="1110" type="traffic_light"/>
    <node id="c111B" x="700" y="1110"/>
    <node id="c112A" x="0" y="1120"/>
    <node id="c112J" x="500" y="1120" type="traffic_light"/>
    <node id="c112B" x="700" y="1120"/>
    <node id="c113A" x="0" y="1130"/>
    <node id="c113J" x="500" y="1130" type="traffic_light"/>
    <node id="c113B" x="700" y="1130"/>
    <node id="c114A" x="0" y="1140"/>
    <node id="c114J" x="500" y="1140" type="traffic_light"/>
    <node id="c114B" x="700" y="1140"/>
    <node id="c115A" x="0" y="1150"/>
    <node id="c115J" x="500" y="1150" type="traffic_light"/>
    <node id="c115B" x="700" y="1150"/>
    <node id="c116A" x="0" y="1160"/>
    <node id="c116J" x="500" y="1160" type="traffic_light"/>
    <node id="c116B" x="700" y="1160"/>
    <node id="c117A" x="0" y="1170"/>
    <node id="c117J" x="500" y="1170" type="traffic_light"/>
    <node id="c117B" x="700" y="1170"/>
    <node id="c118A" x="0" y="1180"/>
    <node id="c118J" x="500" y="1180" type="traffic_light"/>
    <node id="c118B" x="700" y="1180"/>
    <node id="c119A" x="0" y="1190"/>
    <node id="c119J" x="500" y="1190" type="traffic_light"/>
    <node id="c119B" x="700" y="1190"/>
</nodes>
