<additional>
    <!-- yellow from t = 10; vehicles reach the line over several steps -->
    <tlLogic id="c000J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c001J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c002J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c003J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c004J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c005J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c006J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c007J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c008J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c009J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c010J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c011J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c012J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c013J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c014J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c015J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c016J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c017J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c018J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c019J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c020J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c021J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c022J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c023J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c024J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c025J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c026J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c027J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c028J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c029J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c030J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c031J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c032J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c033J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c034J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c035J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c036J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c037J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c038J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c039J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c040J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c041J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c042J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c043J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c044J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c045J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c046J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c047J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c048J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c049J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c050J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c051J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c052J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c053J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c054J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c055J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c056J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c057J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c058J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c059J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c060J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c061J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c062J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c063J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c064J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c065J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c066J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c067J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c068J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c069J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c070J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c071J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c072J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c073J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c074J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c075J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c076J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c077J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c078J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c079J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c080J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c081J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c082J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c083J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c084J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c085J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c086J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c087J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c088J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c089J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c090J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c091J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c092J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c093J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c094J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c095J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c096J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c097J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c098J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c099J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c100J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c101J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c102J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c103J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c104J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c105J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c106J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c107J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c108J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c109J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c110J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c111J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c112J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c113J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c114J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c115J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c116J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c117J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c118J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
    <tlLogic id="c119J" type="static" programID="case" offset="0">
        <phase duration="10" state="G"/>
        <phase duration="4" state="y"/>
        <phase duration="46" state="r"/>
    </tlLogic>
</additional>
