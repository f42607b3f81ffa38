<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,700.00,1190.00" origBoundary="0.00,0.00,700.00,1190.00" projParameter="!"/>

    <edge id="c000_in" from="c000A" to="c000J" priority="-1">
        <lane id="c000_in_0" index="0" speed="13.89" length="500.00" shape="0.00,-1.60 500.00,-1.60"/>
    </edge>
    <edge id="c000_out" from="c000J" to="c000B" priority="-1">
        <lane id="c000_out_0" index="0" speed="13.89" length="200.00" shape="500.00,-1.60 700.00,-1.60"/>
    </edge>
    <edge id="c001_in" from="c001A" to="c001J" priority="-1">
        <lane id="c001_in_0" index="0" speed="13.89" length="500.00" shape="0.00,8.40 500.00,8.40"/>
    </edge>
    <edge id="c001_out" from="c001J" to="c001B" priority="-1">
        <lane id="c001_out_0" index="0" speed="13.89" length="200.00" shape="500.00,8.40 700.00,8.40"/>
    </edge>
    <edge id="c002_in" from="c002A" to="c002J" priority="-1">
        <lane id="c002_in_0" index="0" speed="13.89" length="500.00" shape="0.00,18.40 500.00,18.40"/>
    </edge>
    <edge id="c002_out" from="c002J" to="c002B" priority="-1">
        <lane id="c002_out_0" index="0" speed="13.89" length="200.00" shape="500.00,18.40 700.00,18.40"/>
    </edge>
    <edge id="c003_in" from="c003A" to="c003J" priority="-1">
        <lane id="c003_in_0" index="0" speed="13.89" length="500.00" shape="0.00,28.40 500.00,28.40"/>
    </edge>
    <edge id="c003_out" from="c003J" to="c003B" priority="-1">
        <lane id="c003_out_0" index="0" speed="13.89" length="200.00" shape="500.00,28.40 700.00,28.40"/>
    </edge>
    <edge id="c004_in" from="c004A" to="c004J" priority="-1">
        <lane id="c004_in_0" index="0" speed="13.89" length="500.00" shape="0.00,38.40 500.00,38.40"/>
    </edge>
    <edge id="c004_out" from="c004J" to="c004B" priority="-1">
        <lane id="c004_out_0" index="0" speed="13.89" length="200.00" shape="500.00,38.40 700.00,38.40"/>
    </edge>
    <edge id="c005_in" from="c005A" to="c005J" priority="-1">
        <lane id="c005_in_0" index="0" speed="13.89" length="500.00" shape="0.00,48.40 500.00,48.40"/>
    </edge>
    <edge id="c005_out" from="c005J" to="c005B" priority="-1">
        <lane id="c005_out_0" index="0" speed="13.89" length="200.00" shape="500.00,48.40 700.00,48.40"/>
    </edge>
    <edge id="c006_in" from="c006A" to="c006J" priority="-1">
        <lane id="c006_in_0" index="0" speed="13.89" length="500.00" shape="0.00,58.40 500.00,58.40"/>
    </edge>
    <edge id="c006_out" from="c006J" to="c006B" priority="-1">
        <lane id="c006_out_0" index="0" speed="13.89" length="200.00" shape="500.00,58.40 700.00,58.40"/>
    </edge>
    <edge id="c007_in" from="c007A" to="c007J" priority="-1">
        <lane id="c007_in_0" index="0" speed="13.89" length="500.00" shape="0.00,68.40 500.00,68.40"/>
    </edge>
    <edge id="c007_out" from="c007J" to="c007B" priority="-1">
        <lane id="c007_out_0" index="0" speed="13.89" length="200.00" shape="500.00,68.40 700.00,68.40"/>
    </edge>
    <edge id="c008_in" from="c008A" to="c008J" priority="-1">
        <lane id="c008_in_0" index="0" speed="13.89" length="500.00" shape="0.00,78.40 500.00,78.40"/>
    </edge>
    <edge id="c008_out" from="c008J" to="c008B" priority="-1">
        <lane id="c008_out_0" index="0" speed="13.89" length="200.00" shape="500.00,78.40 700.00,78.40"/>
    </edge>
    <edge id="c009_in" from="c009A" to="c009J" priority="-1">
        <lane id="c009_in_0" index="0" speed="13.89" length="500.00" shape="0.00,88.40 500.00,88.40"/>
    </edge>
    <edge id="c009_out" from="c009J" to="c009B" priority="-1">
        <lane id="c009_out_0" index="0" speed="13.89" length="200.00" shape="500.00,88.40 700.00,88.40"/>
    </edge>
    <edge id="c010_in" from="c010A" to="c010J" priority="-1">
        <lane id="c010_in_0" index="0" speed="13.89" length="500.00" shape="0.00,98.40 500.00,98.40"/>
    </edge>
    <edge id="c010_out" from="c010J" to="c010B" priority="-1">
        <lane id="c010_out_0" index="0" speed="13.89" length="200.00" shape="500.00,98.40 700.00,98.40"/>
    </edge>
    <edge id="c011_in" from="c011A" to="c011J" priority="-1">
        <lane id="c011_in_0" index="0" speed="13.89" length="500.00" shape="0.00,108.40 500.00,108.40"/>
    </edge>
    <edge id="c011_out" from="c011J" to="c011B" priority="-1">
        <lane id="c011_out_0" index="0" speed="13.89" length="200.00" shape="500.00,108.40 700.00,108.40"/>
    </edge>
    <edge id="c012_in" from="c012A" to="c012J" priority="-1">
        <lane id="c012_in_0" index="0" speed="13.89" length="500.00" shape="0.00,118.40 500.00,118.40"/>
    </edge>
    <edge id="c012_out" from="c012J" to="c012B" priority="-1">
        <lane id="c012_out_0" index="0" speed="13.89" length="200.00" shape="500.00,118.40 700.00,118.40"/>
    </edge>
    <edge id="c013_in" from="c013A" to="c013J" priority="-1">
        <lane id="c013_in_0" index="0" speed="13.89" length="500.00" shape="0.00,128.40 500.00,128.40"/>
    </edge>
    <edge id="c013_out" from="c013J" to="c013B" priority="-1">
        <lane id="c013_out_0" index="0" speed="13.89" length="200.00" shape="500.00,128.40 700.00,128.40"/>
    </edge>
    <edge id="c014_in" from="c014A" to="c014J" priority="-1">
        <lane id="c014_in_0" index="0" speed="13.89" length="500.00" shape="0.00,138.40 500.00,138.40"/>
    </edge>
    <edge id="c014_out" from="c014J" to="c014B" priority="-1">
        <lane id="c014_out_0" index="0" speed="13.89" length="200.00" shape="500.00,138.40 700.00,138.40"/>
    </edge>
    <edge id="c015_in" from="c015A" to="c015J" priority="-1">
        <lane id="c015_in_0" index="0" speed="13.89" length="500.00" shape="0.00,148.40 500.00,148.40"/>
    </edge>
    <edge id="c015_out" from="c015J" to="c015B" priority="-1">
        <lane id="c015_out_0" index="0" speed="13.89" length="200.00" shape="500.00,148.40 700.00,148.40"/>
    </edge>
    <edge id="c016_in" from="c016A" to="c016J" priority="-1">
        <lane id="c016_in_0" index="0" speed="13.89" length="500.00" shape="0.00,158.40 500.00,158.40"/>
    </edge>
    <edge id="c016_out" from="c016J" to="c016B" priority="-1">
        <lane id="c016_out_0" index="0" speed="13.89" length="200.00" shape="500.00,158.40 700.00,158.40"/>
    </edge>
    <edge id="c017_in" from="c017A" to="c017J" priority="-1">
        <lane id="c017_in_0" index="0" speed="13.89" length="500.00" shape="0.00,168.40 500.00,168.40"/>
    </edge>
    <edge id="c017_out" from="c017J" to="c017B" priority="-1">
        <lane id="c017_out_0" index="0" speed="13.89" length="200.00" shape="500.00,168.40 700.00,168.40"/>
    </edge>
    <edge id="c018_in" from="c018A" to="c018J" priority="-1">
        <lane id="c018_in_0" index="0" speed="13.89" length="500.00" shape="0.00,178.40 500.00,178.40"/>
    </edge>
    <edge id="c018_out" from="c018J" to="c018B" priority="-1">
        <lane id="c018_out_0" index="0" speed="13.89" length="200.00" shape="500.00,178.40 700.00,178.40"/>
    </edge>
    <edge id="c019_in" from="c019A" to="c019J" priority="-1">
        <lane id="c019_in_0" index="0" speed="13.89" length="500.00" shape="0.00,188.40 500.00,188.40"/>
    </edge>
    <edge id="c019_out" from="c019J" to="c019B" priority="-1">
        <lane id="c019_out_0" index="0" speed="13.89" length="200.00" shape="500.00,188.40 700.00,188.40"/>
    </edge>
    <edge id="c020_in" from="c020A" to="c020J" priority="-1">
        <lane id="c020_in_0" index="0" speed="13.89" length="500.00" shape="0.00,198.40 500.00,198.40"/>
    </edge>
    <edge id="c020_out" from="c020J" to="c020B" priority="-1">
        <lane id="c020_out_0" index="0" speed="13.89" length="200.00" shape="500.00,198.40 700.00,198.40"/>
    </edge>
    <edge id="c021_in" from="c021A" to="c021J" priority="-1">
        <lane id="c021_in_0" index="0" speed="13.89" length="500.00" shape="0.00,208.40 500.00,208.40"/>
    </edge>
    <edge id="c021_out" from="c021J" to="c021B" priority="-1">
        <lane id="c021_out_0" index="0" speed="13.89" length="200.00" shape="500.00,208.40 700.00,208.40"/>
    </edge>
    <edge id="c022_in" from="c022A" to="c022J" priority="-1">
        <lane id="c022_in_0" index="0" speed="13.89" length="500.00" shape="0.00,218.40 500.00,218.40"/>
    </edge>
    <edge id="c022_out" from="c022J" to="c022B" priority="-1">
        <lane id="c022_out_0" index="0" speed="13.89" length="200.00" shape="500.00,218.40 700.00,218.40"/>
    </edge>
    <edge id="c023_in" from="c023A" to="c023J" priority="-1">
        <lane id="c023_in_0" index="0" speed="13.89" length="500.00" shape="0.00,228.40 500.00,228.40"/>
    </edge>
    <edge id="c023_out" from="c023J" to="c023B" priority="-1">
        <lane id="c023_out_0" index="0" speed="13.89" length="200.00" shape="500.00,228.40 700.00,228.40"/>
    </edge>
    <edge id="c024_in" from="c024A" to="c024J" priority="-1">
        <lane id="c024_in_0" index="0" speed="13.89" length="500.00" shape="0.00,238.40 500.00,238.40"/>
    </edge>
    <edge id="c024_out" from="c024J" to="c024B" priority="-1">
        <lane id="c024_out_0" index="0" speed="13.89" length="200.00" shape="500.00,238.40 700.00,238.40"/>
    </edge>
    <edge id="c025_in" from="c025A" to="c025J" priority="-1">
        <lane id="c025_in_0" index="0" speed="13.89" length="500.00" shape="0.00,248.40 500.00,248.40"/>
    </edge>
    <edge id="c025_out" from="c025J" to="c025B" priority="-1">
        <lane id="c025_out_0" index="0" speed="13.89" length="200.00" shape="500.00,248.40 700.00,248.40"/>
    </edge>
    <edge id="c026_in" from="c026A" to="c026J" priority="-1">
        <lane id="c026_in_0" index="0" speed="13.89" length="500.00" shape="0.00,258.40 500.00,258.40"/>
    </edge>
    <edge id="c026_out" from="c026J" to="c026B" priority="-1">
        <lane id="c026_out_0" index="0" speed="13.89" length="200.00" shape="500.00,258.40 700.00,258.40"/>
    </edge>
    <edge id="c027_in" from="c027A" to="c027J" priority="-1">
        <lane id="c027_in_0" index="0" speed="13.89" length="500.00" shape="0.00,268.40 500.00,268.40"/>
    </edge>
    <edge id="c027_out" from="c027J" to="c027B" priority="-1">
        <lane id="c027_out_0" index="0" speed="13.89" length="200.00" shape="500.00,268.40 700.00,268.40"/>
    </edge>
    <edge id="c028_in" from="c028A" to="c028J" priority="-1">
        <lane id="c028_in_0" index="0" speed="13.89" length="500.00" shape="0.00,278.40 500.00,278.40"/>
    </edge>
    <edge id="c028_out" from="c028J" to="c028B" priority="-1">
        <lane id="c028_out_0" index="0" speed="13.89" length="200.00" shape="500.00,278.40 700.00,278.40"/>
    </edge>
    <edge id="c029_in" from="c029A" to="c029J" priority="-1">
        <lane id="c029_in_0" index="0" speed="13.89" length="500.00" shape="0.00,288.40 500.00,288.40"/>
    </edge>
    <edge id="c029_out" from="c029J" to="c029B" priority="-1">
        <lane id="c029_out_0" index="0" speed="13.89" length="200.00" shape="500.00,288.40 700.00,288.40"/>
    </edge>
    <edge id="c030_in" from="c030A" to="c030J" priority="-1">
        <lane id="c030_in_0" index="0" speed="13.89" length="500.00" shape="0.00,298.40 500.00,298.40"/>
    </edge>
    <edge id="c030_out" from="c030J" to="c030B" priority="-1">
        <lane id="c030_out_0" index="0" speed="13.89" length="200.00" shape="500.00,298.40 700.00,298.40"/>
    </edge>
    <edge id="c031_in" from="c031A" to="c031J" priority="-1">
        <lane id="c031_in_0" index="0" speed="13.89" length="500.00" shape="0.00,308.40 500.00,308.40"/>
    </edge>
    <edge id="c031_out" from="c031J" to="c031B" priority="-1">
        <lane id="c031_out_0" index="0" speed="13.89" length="200.00" shape="500.00,308.40 700.00,308.40"/>
    </edge>
    <edge id="c032_in" from="c032A" to="c032J" priority="-1">
        <lane id="c032_in_0" index="0" speed="13.89" length="500.00" shape="0.00,318.40 500.00,318.40"/>
    </edge>
    <edge id="c032_out" from="c032J" to="c032B" priority="-1">
        <lane id="c032_out_0" index="0" speed="13.89" length="200.00" shape="500.00,318.40 700.00,318.40"/>
    </edge>
    <edge id="c033_in" from="c033A" to="c033J" priority="-1">
        <lane id="c033_in_0" index="0" speed="13.89" length="500.00" shape="0.00,328.40 500.00,328.40"/>
    </edge>
    <edge id="c033_out" from="c033J" to="c033B" priority="-1">
        <lane id="c033_out_0" index="0" speed="13.89" length="200.00" shape="500.00,328.40 700.00,328.40"/>
    </edge>
    <edge id="c034_in" from="c034A" to="c034J" priority="-1">
        <lane id="c034_in_0" index="0" speed="13.89" length="500.00" shape="0.00,338.40 500.00,338.40"/>
    </edge>
    <edge id="c034_out" from="c034J" to="c034B" priority="-1">
        <lane id="c034_out_0" index="0" speed="13.89" length="200.00" shape="500.00,338.40 700.00,338.40"/>
    </edge>
    <edge id="c035_in" from="c035A" to="c035J" priority="-1">
        <lane id="c035_in_0" index="0" speed="13.89" length="500.00" shape="0.00,348.40 500.00,348.40"/>
    </edge>
    <edge id="c035_out" from="c035J" to="c035B" priority="-1">
        <lane id="c035_out_0" index="0" speed="13.89" length="200.00" shape="500.00,348.40 700.00,348.40"/>
    </edge>
    <edge id="c036_in" from="c036A" to="c036J" priority="-1">
        <lane id="c036_in_0" index="0" speed="13.89" length="500.00" shape="0.00,358.40 500.00,358.40"/>
    </edge>
    <edge id="c036_out" from="c036J" to="c036B" priority="-1">
        <lane id="c036_out_0" index="0" speed="13.89" length="200.00" shape="500.00,358.40 700.00,358.40"/>
    </edge>
    <edge id="c037_in" from="c037A" to="c037J" priority="-1">
        <lane id="c037_in_0" index="0" speed="13.89" length="500.00" shape="0.00,368.40 500.00,368.40"/>
    </edge>
    <edge id="c037_out" from="c037J" to="c037B" priority="-1">
        <lane id="c037_out_0" index="0" speed="13.89" length="200.00" shape="500.00,368.40 700.00,368.40"/>
    </edge>
    <edge id="c038_in" from="c038A" to="c038J" priority="-1">
        <lane id="c038_in_0" index="0" speed="13.89" length="500.00" shape="0.00,378.40 500.00,378.40"/>
    </edge>
    <edge id="c038_out" from="c038J" to="c038B" priority="-1">
        <lane id="c038_out_0" index="0" speed="13.89" length="200.00" shape="500.00,378.40 700.00,378.40"/>
    </edge>
    <edge id="c039_in" from="c039A" to="c039J" priority="-1">
        <lane id="c039_in_0" index="0" speed="13.89" length="500.00" shape="0.00,388.40 500.00,388.40"/>
    </edge>
    <edge id="c039_out" from="c039J" to="c039B" priority="-1">
        <lane id="c039_out_0" index="0" speed="13.89" length="200.00" shape="500.00,388.40 700.00,388.40"/>
    </edge>
    <edge id="c040_in" from="c040A" to="c040J" priority="-1">
        <lane id="c040_in_0" index="0" speed="13.89" length="500.00" shape="0.00,398.40 500.00,398.40"/>
    </edge>
    <edge id="c040_out" from="c040J" to="c040B" priority="-1">
        <lane id="c040_out_0" index="0" speed="13.89" length="200.00" shape="500.00,398.40 700.00,398.40"/>
    </edge>
    <edge id="c041_in" from="c041A" to="c041J" priority="-1">
        <lane id="c041_in_0" index="0" speed="13.89" length="500.00" shape="0.00,408.40 500.00,408.40"/>
    </edge>
    <edge id="c041_out" from="c041J" to="c041B" priority="-1">
        <lane id="c041_out_0" index="0" speed="13.89" length="200.00" shape="500.00,408.40 700.00,408.40"/>
    </edge>
    <edge id="c042_in" from="c042A" to="c042J" priority="-1">
        <lane id="c042_in_0" index="0" speed="13.89" length="500.00" shape="0.00,418.40 500.00,418.40"/>
    </edge>
    <edge id="c042_out" from="c042J" to="c042B" priority="-1">
        <lane id="c042_out_0" index="0" speed="13.89" length="200.00" shape="500.00,418.40 700.00,418.40"/>
    </edge>
    <edge id="c043_in" from="c043A" to="c043J" priority="-1">
        <lane id="c043_in_0" index="0" speed="13.89" length="500.00" shape="0.00,428.40 500.00,428.40"/>
    </edge>
    <edge id="c043_out" from="c043J" to="c043B" priority="-1">
        <lane id="c043_out_0" index="0" speed="13.89" length="200.00" shape="500.00,428.40 700.00,428.40"/>
    </edge>
    <edge id="c044_in" from="c044A" to="c044J" priority="-1">
        <lane id="c044_in_0" index="0" speed="13.89" length="500.00" shape="0.00,438.40 500.00,438.40"/>
    </edge>
    <edge id="c044_out" from="c044J" to="c044B" priority="-1">
        <lane id="c044_out_0" index="0" speed="13.89" length="200.00" shape="500.00,438.40 700.00,438.40"/>
    </edge>
    <edge id="c045_in" from="c045A" to="c045J" priority="-1">
        <lane id="c045_in_0" index="0" speed="13.89" length="500.00" shape="0.00,448.40 500.00,448.40"/>
    </edge>
    <edge id="c045_out" from="c045J" to="c045B" priority="-1">
        <lane id="c045_out_0" index="0" speed="13.89" length="200.00" shape="500.00,448.40 700.00,448.40"/>
    </edge>
    <edge id="c046_in" from="c046A" to="c046J" priority="-1">
        <lane id="c046_in_0" index="0" speed="13.89" length="500.00" shape="0.00,458.40 500.00,458.40"/>
    </edge>
    <edge id="c046_out" from="c046J" to="c046B" priority="-1">
        <lane id="c046_out_0" index="0" speed="13.89" length="200.00" shape="500.00,458.40 700.00,458.40"/>
    </edge>
    <edge id="c047_in" from="c047A" to="c047J" priority="-1">
        <lane id="c047_in_0" index="0" speed="13.89" length="500.00" shape="0.00,468.40 500.00,468.40"/>
    </edge>
    <edge id="c047_out" from="c047J" to="c047B" priority="-1">
        <lane id="c047_out_0" index="0" speed="13.89" length="200.00" shape="500.00,468.40 700.00,468.40"/>
    </edge>
    <edge id="c048_in" from="c048A" to="c048J" priority="-1">
        <lane id="c048_in_0" index="0" speed="13.89" length="500.00" shape="0.00,478.40 500.00,478.40"/>
    </edge>
    <edge id="c048_out" from="c048J" to="c048B" priority="-1">
        <lane id="c048_out_0" index="0" speed="13.89" length="200.00" shape="500.00,478.40 700.00,478.40"/>
    </edge>
    <edge id="c049_in" from="c049A" to="c049J" priority="-1">
        <lane id="c049_in_0" index="0" speed="13.89" length="500.00" shape="0.00,488.40 500.00,488.40"/>
    </edge>
    <edge id="c049_out" from="c049J" to="c049B" priority="-1">
        <lane id="c049_out_0" index="0" speed="13.89" length="200.00" shape="500.00,488.40 700.00,488.40"/>
    </edge>
    <edge id="c050_in" from="c050A" to="c050J" priority="-1">
        <lane id="c050_in_0" index="0" speed="13.89" length="500.00" shape="0.00,498.40 500.00,498.40"/>
    </edge>
    <edge id="c050_out" from="c050J" to="c050B" priority="-1">
        <lane id="c050_out_0" index="0" speed="13.89" length="200.00" shape="500.00,498.40 700.00,498.40"/>
    </edge>
    <edge id="c051_in" from="c051A" to="c051J" priority="-1">
        <lane id="c051_in_0" index="0" speed="13.89" length="500.00" shape="0.00,508.40 500.00,508.40"/>
    </edge>
    <edge id="c051_out" from="c051J" to="c051B" priority="-1">
        <lane id="c051_out_0" index="0" speed="13.89" length="200.00" shape="500.00,508.40 700.00,508.40"/>
    </edge>
    <edge id="c052_in" from="c052A" to="c052J" priority="-1">
        <lane id="c052_in_0" index="0" speed="13.89" length="500.00" shape="0.00,518.40 500.00,518.40"/>
    </edge>
    <edge id="c052_out" from="c052J" to="c052B" priority="-1">
        <lane id="c052_out_0" index="0" speed="13.89" length="200.00" shape="500.00,518.40 700.00,518.40"/>
    </edge>
    <edge id="c053_in" from="c053A" to="c053J" priority="-1">
        <lane id="c053_in_0" index="0" speed="13.89" length="500.00" shape="0.00,528.40 500.00,528.40"/>
    </edge>
    <edge id="c053_out" from="c053J" to="c053B" priority="-1">
        <lane id="c053_out_0" index="0" speed="13.89" length="200.00" shape="500.00,528.40 700.00,528.40"/>
    </edge>
    <edge id="c054_in" from="c054A" to="c054J" priority="-1">
        <lane id="c054_in_0" index="0" speed="13.89" length="500.00" shape="0.00,538.40 500.00,538.40"/>
    </edge>
    <edge id="c054_out" from="c054J" to="c054B" priority="-1">
        <lane id="c054_out_0" index="0" speed="13.89" length="200.00" shape="500.00,538.40 700.00,538.40"/>
    </edge>
    <edge id="c055_in" from="c055A" to="c055J" priority="-1">
        <lane id="c055_in_0" index="0" speed="13.89" length="500.00" shape="0.00,548.40 500.00,548.40"/>
    </edge>
    <edge id="c055_out" from="c055J" to="c055B" priority="-1">
        <lane id="c055_out_0" index="0" speed="13.89" length="200.00" shape="500.00,548.40 700.00,548.40"/>
    </edge>
    <edge id="c056_in" from="c056A" to="c056J" priority="-1">
        <lane id="c056_in_0" index="0" speed="13.89" length="500.00" shape="0.00,558.40 500.00,558.40"/>
    </edge>
    <edge id="c056_out" from="c056J" to="c056B" priority="-1">
        <lane id="c056_out_0" index="0" speed="13.89" length="200.00" shape="500.00,558.40 700.00,558.40"/>
    </edge>
    <edge id="c057_in" from="c057A" to="c057J" priority="-1">
        <lane id="c057_in_0" index="0" speed="13.89" length="500.00" shape="0.00,568.40 500.00,568.40"/>
    </edge>
    <edge id="c057_out" from="c057J" to="c057B" priority="-1">
        <lane id="c057_out_0" index="0" speed="13.89" length="200.00" shape="500.00,568.40 700.00,568.40"/>
    </edge>
    <edge id="c058_in" from="c058A" to="c058J" priority="-1">
        <lane id="c058_in_0" index="0" speed="13.89" length="500.00" shape="0.00,578.40 500.00,578.40"/>
    </edge>
    <edge id="c058_out" from="c058J" to="c058B" priority="-1">
        <lane id="c058_out_0" index="0" speed="13.89" length="200.00" shape="500.00,578.40 700.00,578.40"/>
    </edge>
    <edge id="c059_in" from="c059A" to="c059J" priority="-1">
        <lane id="c059_in_0" index="0" speed="13.89" length="500.00" shape="0.00,588.40 500.00,588.40"/>
    </edge>
    <edge id="c059_out" from="c059J" to="c059B" priority="-1">
        <lane id="c059_out_0" index="0" speed="13.89" length="200.00" shape="500.00,588.40 700.00,588.40"/>
    </edge>
    <edge id="c060_in" from="c060A" to="c060J" priority="-1">
        <lane id="c060_in_0" index="0" speed="13.89" length="500.00" shape="0.00,598.40 500.00,598.40"/>
    </edge>
    <edge id="c060_out" from="c060J" to="c060B" priority="-1">
        <lane id="c060_out_0" index="0" speed="13.89" length="200.00" shape="500.00,598.40 700.00,598.40"/>
    </edge>
    <edge id="c061_in" from="c061A" to="c061J" priority="-1">
        <lane id="c061_in_0" index="0" speed="13.89" length="500.00" shape="0.00,608.40 500.00,608.40"/>
    </edge>
    <edge id="c061_out" from="c061J" to="c061B" priority="-1">
        <lane id="c061_out_0" index="0" speed="13.89" length="200.00" shape="500.00,608.40 700.00,608.40"/>
    </edge>
    <edge id="c062_in" from="c062A" to="c062J" priority="-1">
        <lane id="c062_in_0" index="0" speed="13.89" length="500.00" shape="0.00,618.40 500.00,618.40"/>
    </edge>
    <edge id="c062_out" from="c062J" to="c062B" priority="-1">
        <lane id="c062_out_0" index="0" speed="13.89" length="200.00" shape="500.00,618.40 700.00,618.40"/>
    </edge>
    <edge id="c063_in" from="c063A" to="c063J" priority="-1">
        <lane id="c063_in_0" index="0" speed="13.89" length="500.00" shape="0.00,628.40 500.00,628.40"/>
    </edge>
    <edge id="c063_out" from="c063J" to="c063B" priority="-1">
        <lane id="c063_out_0" index="0" speed="13.89" length="200.00" shape="500.00,628.40 700.00,628.40"/>
    </edge>
    <edge id="c064_in" from="c064A" to="c064J" priority="-1">
        <lane id="c064_in_0" index="0" speed="13.89" length="500.00" shape="0.00,638.40 500.00,638.40"/>
    </edge>
    <edge id="c064_out" from="c064J" to="c064B" priority="-1">
        <lane id="c064_out_0" index="0" speed="13.89" length="200.00" shape="500.00,638.40 700.00,638.40"/>
    </edge>
    <edge id="c065_in" from="c065A" to="c065J" priority="-1">
        <lane id="c065_in_0" index="0" speed="13.89" length="500.00" shape="0.00,648.40 500.00,648.40"/>
    </edge>
    <edge id="c065_out" from="c065J" to="c065B" priority="-1">
        <lane id="c065_out_0" index="0" speed="13.89" length="200.00" shape="500.00,648.40 700.00,648.40"/>
    </edge>
    <edge id="c066_in" from="c066A" to="c066J" priority="-1">
        <lane id="c066_in_0" index="0" speed="13.89" length="500.00" shape="0.00,658.40 500.00,658.40"/>
    </edge>
    <edge id="c066_out" from="c066J" to="c066B" priority="-1">
        <lane id="c066_out_0" index="0" speed="13.89" length="200.00" shape="500.00,658.40 700.00,658.40"/>
    </edge>
    <edge id="c067_in" from="c067A" to="c067J" priority="-1">
        <lane id="c067_in_0" index="0" speed="13.89" length="500.00" shape="0.00,668.40 500.00,668.40"/>
    </edge>
    <edge id="c067_out" from="c067J" to="c067B" priority="-1">
        <lane id="c067_out_0" index="0" speed="13.89" length="200.00" shape="500.00,668.40 700.00,668.40"/>
    </edge>
    <edge id="c068_in" from="c068A" to="c068J" priority="-1">
        <lane id="c068_in_0" index="0" speed="13.89" length="500.00" shape="0.00,678.40 500.00,678.40"/>
    </edge>
    <edge id="c068_out" from="c068J" to="c068B" priority="-1">
        <lane id="c068_out_0" index="0" speed="13.89" length="200.00" shape="500.00,678.40 700.00,678.40"/>
    </edge>
    <edge id="c069_in" from="c069A" to="c069J" priority="-1">
        <lane id="c069_in_0" index="0" speed="13.89" length="500.00" shape="0.00,688.40 500.00,688.40"/>
    </edge>
    <edge id="c069_out" from="c069J" to="c069B" priority="-1">
        <lane id="c069_out_0" index="0" speed="13.89" length="200.00" shape="500.00,688.40 700.00,688.40"/>
    </edge>
    <edge id="c070_in" from="c070A" to="c070J" priority="-1">
        <lane id="c070_in_0" index="0" speed="13.89" length="500.00" shape="0.00,698.40 500.00,698.40"/>
    </edge>
    <edge id="c070_out" from="c070J" to="c070B" priority="-1">
        <lane id="c070_out_0" index="0" speed="13.89" length="200.00" shape="500.00,698.40 700.00,698.40"/>
    </edge>
    <edge id="c071_in" from="c071A" to="c071J" priority="-1">
        <lane id="c071_in_0" index="0" speed="13.89" length="500.00" shape="0.00,708.40 500.00,708.40"/>
    </edge>
    <edge id="c071_out" from="c071J" to="c071B" priority="-1">
        <lane id="c071_out_0" index="0" speed="13.89" length="200.00" shape="500.00,708.40 700.00,708.40"/>
    </edge>
    <edge id="c072_in" from="c072A" to="c072J" priority="-1">
        <lane id="c072_in_0" index="0" speed="13.89" length="500.00" shape="0.00,718.40 500.00,718.40"/>
    </edge>
    <edge id="c072_out" from="c072J" to="c072B" priority="-1">
        <lane id="c072_out_0" index="0" speed="13.89" length="200.00" shape="500.00,718.40 700.00,718.40"/>
    </edge>
    <edge id="c073_in" from="c073A" to="c073J" priority="-1">
        <lane id="c073_in_0" index="0" speed="13.89" length="500.00" shape="0.00,728.40 500.00,728.40"/>
    </edge>
    <edge id="c073_out" from="c073J" to="c073B" priority="-1">
        <lane id="c073_out_0" index="0" speed="13.89" length="200.00" shape="500.00,728.40 700.00,728.40"/>
    </edge>
    <edge id="c074_in" from="c074A" to="c074J" priority="-1">
        <lane id="c074_in_0" index="0" speed="13.89" length="500.00" shape="0.00,738.40 500.00,738.40"/>
    </edge>
    <edge id="c074_out" from="c074J" to="c074B" priority="-1">
        <lane id="c074_out_0" index="0" speed="13.89" length="200.00" shape="500.00,738.40 700.00,738.40"/>
    </edge>
    <edge id="c075_in" from="c075A" to="c075J" priority="-1">
        <lane id="c075_in_0" index="0" speed="13.89" length="500.00" shape="0.00,748.40 500.00,748.40"/>
    </edge>
    <edge id="c075_out" from="c075J" to="c075B" priority="-1">
        <lane id="c075_out_0" index="0" speed="13.89" length="200.00" shape="500.00,748.40 700.00,748.40"/>
    </edge>
    <edge id="c076_in" from="c076A" to="c076J" priority="-1">
        <lane id="c076_in_0" index="0" speed="13.89" length="500.00" shape="0.00,758.40 500.00,758.40"/>
    </edge>
    <edge id="c076_out" from="c076J" to="c076B" priority="-1">
        <lane id="c076_out_0" index="0" speed="13.89" length="200.00" shape="500.00,758.40 700.00,758.40"/>
    </edge>
    <edge id="c077_in" from="c077A" to="c077J" priority="-1">
        <lane id="c077_in_0" index="0" speed="13.89" length="500.00" shape="0.00,768.40 500.00,768.40"/>
    </edge>
    <edge id="c077_out" from="c077J" to="c077B" priority="-1">
        <lane id="c077_out_0" index="0" speed="13.89" length="200.00" shape="500.00,768.40 700.00,768.40"/>
    </edge>
    <edge id="c078_in" from="c078A" to="c078J" priority="-1">
        <lane id="c078_in_0" index="0" speed="13.89" length="500.00" shape="0.00,778.40 500.00,778.40"/>
    </edge>
    <edge id="c078_out" from="c078J" to="c078B" priority="-1">
        <lane id="c078_out_0" index="0" speed="13.89" length="200.00" shape="500.00,778.40 700.00,778.40"/>
    </edge>
    <edge id="c079_in" from="c079A" to="c079J" priority="-1">
        <lane id="c079_in_0" index="0" speed="13.89" length="500.00" shape="0.00,788.40 500.00,788.40"/>
    </edge>
    <edge id="c079_out" from="c079J" to="c079B" priority="-1">
        <lane id="c079_out_0" index="0" speed="13.89" length="200.00" shape="500.00,788.40 700.00,788.40"/>
    </edge>
    <edge id="c080_in" from="c080A" to="c080J" priority="-1">
        <lane id="c080_in_0" index="0" speed="13.89" length="500.00" shape="0.00,798.40 500.00,798.40"/>
    </edge>
    <edge id="c080_out" from="c080J" to="c080B" priority="-1">
        <lane id="c080_out_0" index="0" speed="13.89" length="200.00" shape="500.00,798.40 700.00,798.40"/>
    </edge>
    <edge id="c081_in" from="c081A" to="c081J" priority="-1">
        <lane id="c081_in_0" index="0" speed="13.89" length="500.00" shape="0.00,808.40 500.00,808.40"/>
    </edge>
    <edge id="c081_out" from="c081J" to="c081B" priority="-1">
        <lane id="c081_out_0" index="0" speed="13.89" length="200.00" shape="500.00,808.40 700.00,808.40"/>
    </edge>
    <edge id="c082_in" from="c082A" to="c082J" priority="-1">
        <lane id="c082_in_0" index="0" speed="13.89" length="500.00" shape="0.00,818.40 500.00,818.40"/>
    </edge>
    <edge id="c082_out" from="c082J" to="c082B" priority="-1">
        <lane id="c082_out_0" index="0" speed="13.89" length="200.00" shape="500.00,818.40 700.00,818.40"/>
    </edge>
    <edge id="c083_in" from="c083A" to="c083J" priority="-1">
        <lane id="c083_in_0" index="0" speed="13.89" length="500.00" shape="0.00,828.40 500.00,828.40"/>
    </edge>
    <edge id="c083_out" from="c083J" to="c083B" priority="-1">
        <lane id="c083_out_0" index="0" speed="13.89" length="200.00" shape="500.00,828.40 700.00,828.40"/>
    </edge>
    <edge id="c084_in" from="c084A" to="c084J" priority="-1">
        <lane id="c084_in_0" index="0" speed="13.89" length="500.00" shape="0.00,838.40 500.00,838.40"/>
    </edge>
    <edge id="c084_out" from="c084J" to="c084B" priority="-1">
        <lane id="c084_out_0" index="0" speed="13.89" length="200.00" shape="500.00,838.40 700.00,838.40"/>
    </edge>
    <edge id="c085_in" from="c085A" to="c085J" priority="-1">
        <lane id="c085_in_0" index="0" speed="13.89" length="500.00" shape="0.00,848.40 500.00,848.40"/>
    </edge>
    <edge id="c085_out" from="c085J" to="c085B" priority="-1">
        <lane id="c085_out_0" index="0" speed="13.89" length="200.00" shape="500.00,848.40 700.00,848.40"/>
    </edge>
    <edge id="c086_in" from="c086A" to="c086J" priority="-1">
        <lane id="c086_in_0" index="0" speed="13.89" length="500.00" shape="0.00,858.40 500.00,858.40"/>
    </edge>
    <edge id="c086_out" from="c086J" to="c086B" priority="-1">
        <lane id="c086_out_0" index="0" speed="13.89" length="200.00" shape="500.00,858.40 700.00,858.40"/>
    </edge>
    <edge id="c087_in" from="c087A" to="c087J" priority="-1">
        <lane id="c087_in_0" index="0" speed="13.89" length="500.00" shape="0.00,868.40 500.00,868.40"/>
    </edge>
    <edge id="c087_out" from="c087J" to="c087B" priority="-1">
        <lane id="c087_out_0" index="0" speed="13.89" length="200.00" shape="500.00,868.40 700.00,868.40"/>
    </edge>
    <edge id="c088_in" from="c088A" to="c088J" priority="-1">
        <lane id="c088_in_0" index="0" speed="13.89" length="500.00" shape="0.00,878.40 500.00,878.40"/>
    </edge>
    <edge id="c088_out" from="c088J" to="c088B" priority="-1">
        <lane id="c088_out_0" index="0" speed="13.89" length="200.00" shape="500.00,878.40 700.00,878.40"/>
    </edge>
    <edge id="c089_in" from="c089A" to="c089J" priority="-1">
        <lane id="c089_in_0" index="0" speed="13.89" length="500.00" shape="0.00,888.40 500.00,888.40"/>
    </edge>
    <edge id="c089_out" from="c089J" to="c089B" priority="-1">
        <lane id="c089_out_0" index="0" speed="13.89" length="200.00" shape="500.00,888.40 700.00,888.40"/>
    </edge>
    <edge id="c090_in" from="c090A" to="c090J" priority="-1">
        <lane id="c090_in_0" index="0" speed="13.89" length="500.00" shape="0.00,898.40 500.00,898.40"/>
    </edge>
    <edge id="c090_out" from="c090J" to="c090B" priority="-1">
        <lane id="c090_out_0" index="0" speed="13.89" length="200.00" shape="500.00,898.40 700.00,898.40"/>
    </edge>
    <edge id="c091_in" from="c091A" to="c091J" priority="-1">
        <lane id="c091_in_0" index="0" speed="13.89" length="500.00" shape="0.00,908.40 500.00,908.40"/>
    </edge>
    <edge id="c091_out" from="c091J" to="c091B" priority="-1">
        <lane id="c091_out_0" index="0" speed="13.89" length="200.00" shape="500.00,908.40 700.00,908.40"/>
    </edge>
    <edge id="c092_in" from="c092A" to="c092J" priority="-1">
        <lane id="c092_in_0" index="0" speed="13.89" length="500.00" shape="0.00,918.40 500.00,918.40"/>
    </edge>
    <edge id="c092_out" from="c092J" to="c092B" priority="-1">
        <lane id="c092_out_0" index="0" speed="13.89" length="200.00" shape="500.00,918.40 700.00,918.40"/>
    </edge>
    <edge id="c093_in" from="c093A" to="c093J" priority="-1">
        <lane id="c093_in_0" index="0" speed="13.89" length="500.00" shape="0.00,928.40 500.00,928.40"/>
    </edge>
    <edge id="c093_out" from="c093J" to="c093B" priority="-1">
        <lane id="c093_out_0" index="0" speed="13.89" length="200.00" shape="500.00,928.40 700.00,928.40"/>
    </edge>
    <edge id="c094_in" from="c094A" to="c094J" priority="-1">
        <lane id="c094_in_0" index="0" speed="13.89" length="500.00" shape="0.00,938.40 500.00,938.40"/>
    </edge>
    <edge id="c094_out" from="c094J" to="c094B" priority="-1">
        <lane id="c094_out_0" index="0" speed="13.89" length="200.00" shape="500.00,938.40 700.00,938.40"/>
    </edge>
    <edge id="c095_in" from="c095A" to="c095J" priority="-1">
        <lane id="c095_in_0" index="0" speed="13.89" length="500.00" shape="0.00,948.40 500.00,948.40"/>
    </edge>
    <edge id="c095_out" from="c095J" to="c095B" priority="-1">
        <lane id="c095_out_0" index="0" speed="13.89" length="200.00" shape="500.00,948.40 700.00,948.40"/>
    </edge>
    <edge id="c096_in" from="c096A" to="c096J" priority="-1">
        <lane id="c096_in_0" index="0" speed="13.89" length="500.00" shape="0.00,958.40 500.00,958.40"/>
    </edge>
    <edge id="c096_out" from="c096J" to="c096B" priority="-1">
        <lane id="c096_out_0" index="0" speed="13.89" length="200.00" shape="500.00,958.40 700.00,958.40"/>
    </edge>
    <edge id="c097_in" from="c097A" to="c097J" priority="-1">
        <lane id="c097_in_0" index="0" speed="13.89" length="500.00" shape="0.00,968.40 500.00,968.40"/>
    </edge>
    <edge id="c097_out" from="c097J" to="c097B" priority="-1">
        <lane id="c097_out_0" index="0" speed="13.89" length="200.00" shape="500.00,968.40 700.00,968.40"/>
    </edge>
    <edge id="c098_in" from="c098A" to="c098J" priority="-1">
        <lane id="c098_in_0" index="0" speed="13.89" length="500.00" shape="0.00,978.40 500.00,978.40"/>
    </edge>
    <edge id="c098_out" from="c098J" to="c098B" priority="-1">
        <lane id="c098_out_0" index="0" speed="13.89" length="200.00" shape="500.00,978.40 700.00,978.40"/>
    </edge>
    <edge id="c099_in" from="c099A" to="c099J" priority="-1">
        <lane id="c099_in_0" index="0" speed="13.89" length="500.00" shape="0.00,988.40 500.00,988.40"/>
    </edge>
    <edge id="c099_out" from="c099J" to="c099B" priority="-1">
        <lane id="c099_out_0" index="0" speed="13.89" length="200.00" shape="500.00,988.40 700.00,988.40"/>
    </edge>
    <edge id="c100_in" from="c100A" to="c100J" priority="-1">
        <lane id="c100_in_0" index="0" speed="13.89" length="500.00" shape="0.00,998.40 500.00,998.40"/>
    </edge>
    <edge id="c100_out" from="c100J" to="c100B" priority="-1">
        <lane id="c100_out_0" index="0" speed="13.89" length="200.00" shape="500.00,998.40 700.00,998.40"/>
    </edge>
    <edge id="c101_in" from="c101A" to="c101J" priority="-1">
        <lane id="c101_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1008.40 500.00,1008.40"/>
    </edge>
    <edge id="c101_out" from="c101J" to="c101B" priority="-1">
        <lane id="c101_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1008.40 700.00,1008.40"/>
    </edge>
    <edge id="c102_in" from="c102A" to="c102J" priority="-1">
        <lane id="c102_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1018.40 500.00,1018.40"/>
    </edge>
    <edge id="c102_out" from="c102J" to="c102B" priority="-1">
        <lane id="c102_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1018.40 700.00,1018.40"/>
    </edge>
    <edge id="c103_in" from="c103A" to="c103J" priority="-1">
        <lane id="c103_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1028.40 500.00,1028.40"/>
    </edge>
    <edge id="c103_out" from="c103J" to="c103B" priority="-1">
        <lane id="c103_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1028.40 700.00,1028.40"/>
    </edge>
    <edge id="c104_in" from="c104A" to="c104J" priority="-1">
        <lane id="c104_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1038.40 500.00,1038.40"/>
    </edge>
    <edge id="c104_out" from="c104J" to="c104B" priority="-1">
        <lane id="c104_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1038.40 700.00,1038.40"/>
    </edge>
    <edge id="c105_in" from="c105A" to="c105J" priority="-1">
        <lane id="c105_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1048.40 500.00,1048.40"/>
    </edge>
    <edge id="c105_out" from="c105J" to="c105B" priority="-1">
        <lane id="c105_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1048.40 700.00,1048.40"/>
    </edge>
    <edge id="c106_in" from="c106A" to="c106J" priority="-1">
        <lane id="c106_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1058.40 500.00,1058.40"/>
    </edge>
    <edge id="c106_out" from="c106J" to="c106B" priority="-1">
        <lane id="c106_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1058.40 700.00,1058.40"/>
    </edge>
    <edge id="c107_in" from="c107A" to="c107J" priority="-1">
        <lane id="c107_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1068.40 500.00,1068.40"/>
    </edge>
    <edge id="c107_out" from="c107J" to="c107B" priority="-1">
        <lane id="c107_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1068.40 700.00,1068.40"/>
    </edge>
    <edge id="c108_in" from="c108A" to="c108J" priority="-1">
        <lane id="c108_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1078.40 500.00,1078.40"/>
    </edge>
    <edge id="c108_out" from="c108J" to="c108B" priority="-1">
        <lane id="c108_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1078.40 700.00,1078.40"/>
    </edge>
    <edge id="c109_in" from="c109A" to="c109J" priority="-1">
        <lane id="c109_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1088.40 500.00,1088.40"/>
    </edge>
    <edge id="c109_out" from="c109J" to="c109B" priority="-1">
        <lane id="c109_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1088.40 700.00,1088.40"/>
    </edge>
    <edge id="c110_in" from="c110A" to="c110J" priority="-1">
        <lane id="c110_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1098.40 500.00,1098.40"/>
    </edge>
    <edge id="c110_out" from="c110J" to="c110B" priority="-1">
        <lane id="c110_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1098.40 700.00,1098.40"/>
    </edge>
    <edge id="c111_in" from="c111A" to="c111J" priority="-1">
        <lane id="c111_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1108.40 500.00,1108.40"/>
    </edge>
    <edge id="c111_out" from="c111J" to="c111B" priority="-1">
        <lane id="c111_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1108.40 700.00,1108.40"/>
    </edge>
    <edge id="c112_in" from="c112A" to="c112J" priority="-1">
        <lane id="c112_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1118.40 500.00,1118.40"/>
    </edge>
    <edge id="c112_out" from="c112J" to="c112B" priority="-1">
        <lane id="c112_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1118.40 700.00,1118.40"/>
    </edge>
    <edge id="c113_in" from="c113A" to="c113J" priority="-1">
        <lane id="c113_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1128.40 500.00,1128.40"/>
    </edge>
    <edge id="c113_out" from="c113J" to="c113B" priority="-1">
        <lane id="c113_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1128.40 700.00,1128.40"/>
    </edge>
    <edge id="c114_in" from="c114A" to="c114J" priority="-1">
        <lane id="c114_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1138.40 500.00,1138.40"/>
    </edge>
    <edge id="c114_out" from="c114J" to="c114B" priority="-1">
        <lane id="c114_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1138.40 700.00,1138.40"/>
    </edge>
    <edge id="c115_in" from="c115A" to="c115J" priority="-1">
        <lane id="c115_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1148.40 500.00,1148.40"/>
    </edge>
    <edge id="c115_out" from="c115J" to="c115B" priority="-1">
        <lane id="c115_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1148.40 700.00,1148.40"/>
    </edge>
    <edge id="c116_in" from="c116A" to="c116J" priority="-1">
        <lane id="c116_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1158.40 500.00,1158.40"/>
    </edge>
    <edge id="c116_out" from="c116J" to="c116B" priority="-1">
        <lane id="c116_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1158.40 700.00,1158.40"/>
    </edge>
    <edge id="c117_in" from="c117A" to="c117J" priority="-1">
        <lane id="c117_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1168.40 500.00,1168.40"/>
    </edge>
    <edge id="c117_out" from="c117J" to="c117B" priority="-1">
        <lane id="c117_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1168.40 700.00,1168.40"/>
    </edge>
    <edge id="c118_in" from="c118A" to="c118J" priority="-1">
        <lane id="c118_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1178.40 500.00,1178.40"/>
    </edge>
    <edge id="c118_out" from="c118J" to="c118B" priority="-1">
        <lane id="c118_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1178.40 700.00,1178.40"/>
    </edge>
    <edge id="c119_in" from="c119A" to="c119J" priority="-1">
        <lane id="c119_in_0" index="0" speed="13.89" length="500.00" shape="0.00,1188.40 500.00,1188.40"/>
    </edge>
    <edge id="c119_out" from="c119J" to="c119B" priority="-1">
        <lane id="c119_out_0" index="0" speed="13.89" length="200.00" shape="500.00,1188.40 700.00,1188.40"/>
    </edge>

    <tlLogic id="c000J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c001J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c002J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c003J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c004J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c005J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c006J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c007J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c008J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c009J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c010J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c011J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c012J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c013J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c014J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c015J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c016J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c017J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c018J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c019J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c020J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c021J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c022J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c023J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c024J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c025J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c026J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c027J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c028J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c029J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c030J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c031J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c032J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c033J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c034J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c035J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c036J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c037J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c038J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c039J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c040J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c041J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c042J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c043J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c044J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c045J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c046J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c047J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c048J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c049J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c050J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c051J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c052J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c053J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c054J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c055J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c056J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c057J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c058J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c059J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c060J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c061J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c062J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c063J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c064J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c065J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c066J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c067J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c068J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c069J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c070J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c071J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c072J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c073J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c074J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c075J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c076J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c077J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c078J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c079J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c080J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c081J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c082J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c083J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c084J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c085J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c086J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c087J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c088J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c089J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c090J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c091J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c092J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c093J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c094J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c095J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c096J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c097J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c098J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c099J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c100J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c101J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c102J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c103J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c104J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c105J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c106J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c107J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c108J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c109J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c110J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c111J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c112J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c113J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c114J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c115J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c116J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c117J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c118J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="c119J" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>

    <junction id="c000A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="c000B" type="dead_end" x="700.00" y="0.00" incLanes="c000_out_0" intLanes="" shape="700.00,-3.20 700.00,0.00"/>
    <junction id="c000J" type="traffic_light" x="500.00" y="0.00" incLanes="c000_in_0" intLanes="" shape="500.00,0.00 500.00,-3.20 500.00,0.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c001A" type="dead_end" x="0.00" y="10.00" incLanes="" intLanes="" shape="0.00,10.00 0.00,6.80"/>
    <junction id="c001B" type="dead_end" x="700.00" y="10.00" incLanes="c001_out_0" intLanes="" shape="700.00,6.80 700.00,10.00"/>
    <junction id="c001J" type="traffic_light" x="500.00" y="10.00" incLanes="c001_in_0" intLanes="" shape="500.00,10.00 500.00,6.80 500.00,10.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c002A" type="dead_end" x="0.00" y="20.00" incLanes="" intLanes="" shape="0.00,20.00 0.00,16.80"/>
    <junction id="c002B" type="dead_end" x="700.00" y="20.00" incLanes="c002_out_0" intLanes="" shape="700.00,16.80 700.00,20.00"/>
    <junction id="c002J" type="traffic_light" x="500.00" y="20.00" incLanes="c002_in_0" intLanes="" shape="500.00,20.00 500.00,16.80 500.00,20.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c003A" type="dead_end" x="0.00" y="30.00" incLanes="" intLanes="" shape="0.00,30.00 0.00,26.80"/>
    <junction id="c003B" type="dead_end" x="700.00" y="30.00" incLanes="c003_out_0" intLanes="" shape="700.00,26.80 700.00,30.00"/>
    <junction id="c003J" type="traffic_light" x="500.00" y="30.00" incLanes="c003_in_0" intLanes="" shape="500.00,30.00 500.00,26.80 500.00,30.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c004A" type="dead_end" x="0.00" y="40.00" incLanes="" intLanes="" shape="0.00,40.00 0.00,36.80"/>
    <junction id="c004B" type="dead_end" x="700.00" y="40.00" incLanes="c004_out_0" intLanes="" shape="700.00,36.80 700.00,40.00"/>
    <junction id="c004J" type="traffic_light" x="500.00" y="40.00" incLanes="c004_in_0" intLanes="" shape="500.00,40.00 500.00,36.80 500.00,40.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c005A" type="dead_end" x="0.00" y="50.00" incLanes="" intLanes="" shape="0.00,50.00 0.00,46.80"/>
    <junction id="c005B" type="dead_end" x="700.00" y="50.00" incLanes="c005_out_0" intLanes="" shape="700.00,46.80 700.00,50.00"/>
    <junction id="c005J" type="traffic_light" x="500.00" y="50.00" incLanes="c005_in_0" intLanes="" shape="500.00,50.00 500.00,46.80 500.00,50.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c006A" type="dead_end" x="0.00" y="60.00" incLanes="" intLanes="" shape="0.00,60.00 0.00,56.80"/>
    <junction id="c006B" type="dead_end" x="700.00" y="60.00" incLanes="c006_out_0" intLanes="" shape="700.00,56.80 700.00,60.00"/>
    <junction id="c006J" type="traffic_light" x="500.00" y="60.00" incLanes="c006_in_0" intLanes="" shape="500.00,60.00 500.00,56.80 500.00,60.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c007A" type="dead_end" x="0.00" y="70.00" incLanes="" intLanes="" shape="0.00,70.00 0.00,66.80"/>
    <junction id="c007B" type="dead_end" x="700.00" y="70.00" incLanes="c007_out_0" intLanes="" shape="700.00,66.80 700.00,70.00"/>
    <junction id="c007J" type="traffic_light" x="500.00" y="70.00" incLanes="c007_in_0" intLanes="" shape="500.00,70.00 500.00,66.80 500.00,70.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c008A" type="dead_end" x="0.00" y="80.00" incLanes="" intLanes="" shape="0.00,80.00 0.00,76.80"/>
    <junction id="c008B" type="dead_end" x="700.00" y="80.00" incLanes="c008_out_0" intLanes="" shape="700.00,76.80 700.00,80.00"/>
    <junction id="c008J" type="traffic_light" x="500.00" y="80.00" incLanes="c008_in_0" intLanes="" shape="500.00,80.00 500.00,76.80 500.00,80.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c009A" type="dead_end" x="0.00" y="90.00" incLanes="" intLanes="" shape="0.00,90.00 0.00,86.80"/>
    <junction id="c009B" type="dead_end" x="700.00" y="90.00" incLanes="c009_out_0" intLanes="" shape="700.00,86.80 700.00,90.00"/>
    <junction id="c009J" type="traffic_light" x="500.00" y="90.00" incLanes="c009_in_0" intLanes="" shape="500.00,90.00 500.00,86.80 500.00,90.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c010A" type="dead_end" x="0.00" y="100.00" incLanes="" intLanes="" shape="0.00,100.00 0.00,96.80"/>
    <junction id="c010B" type="dead_end" x="700.00" y="100.00" incLanes="c010_out_0" intLanes="" shape="700.00,96.80 700.00,100.00"/>
    <junction id="c010J" type="traffic_light" x="500.00" y="100.00" incLanes="c010_in_0" intLanes="" shape="500.00,100.00 500.00,96.80 500.00,100.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c011A" type="dead_end" x="0.00" y="110.00" incLanes="" intLanes="" shape="0.00,110.00 0.00,106.80"/>
    <junction id="c011B" type="dead_end" x="700.00" y="110.00" incLanes="c011_out_0" intLanes="" shape="700.00,106.80 700.00,110.00"/>
    <junction id="c011J" type="traffic_light" x="500.00" y="110.00" incLanes="c011_in_0" intLanes="" shape="500.00,110.00 500.00,106.80 500.00,110.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c012A" type="dead_end" x="0.00" y="120.00" incLanes="" intLanes="" shape="0.00,120.00 0.00,116.80"/>
    <junction id="c012B" type="dead_end" x="700.00" y="120.00" incLanes="c012_out_0" intLanes="" shape="700.00,116.80 700.00,120.00"/>
    <junction id="c012J" type="traffic_light" x="500.00" y="120.00" incLanes="c012_in_0" intLanes="" shape="500.00,120.00 500.00,116.80 500.00,120.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c013A" type="dead_end" x="0.00" y="130.00" incLanes="" intLanes="" shape="0.00,130.00 0.00,126.80"/>
    <junction id="c013B" type="dead_end" x="700.00" y="130.00" incLanes="c013_out_0" intLanes="" shape="700.00,126.80 700.00,130.00"/>
    <junction id="c013J" type="traffic_light" x="500.00" y="130.00" incLanes="c013_in_0" intLanes="" shape="500.00,130.00 500.00,126.80 500.00,130.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c014A" type="dead_end" x="0.00" y="140.00" incLanes="" intLanes="" shape="0.00,140.00 0.00,136.80"/>
    <junction id="c014B" type="dead_end" x="700.00" y="140.00" incLanes="c014_out_0" intLanes="" shape="700.00,136.80 700.00,140.00"/>
    <junction id="c014J" type="traffic_light" x="500.00" y="140.00" incLanes="c014_in_0" intLanes="" shape="500.00,140.00 500.00,136.80 500.00,140.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c015A" type="dead_end" x="0.00" y="150.00" incLanes="" intLanes="" shape="0.00,150.00 0.00,146.80"/>
    <junction id="c015B" type="dead_end" x="700.00" y="150.00" incLanes="c015_out_0" intLanes="" shape="700.00,146.80 700.00,150.00"/>
    <junction id="c015J" type="traffic_light" x="500.00" y="150.00" incLanes="c015_in_0" intLanes="" shape="500.00,150.00 500.00,146.80 500.00,150.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c016A" type="dead_end" x="0.00" y="160.00" incLanes="" intLanes="" shape="0.00,160.00 0.00,156.80"/>
    <junction id="c016B" type="dead_end" x="700.00" y="160.00" incLanes="c016_out_0" intLanes="" shape="700.00,156.80 700.00,160.00"/>
    <junction id="c016J" type="traffic_light" x="500.00" y="160.00" incLanes="c016_in_0" intLanes="" shape="500.00,160.00 500.00,156.80 500.00,160.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c017A" type="dead_end" x="0.00" y="170.00" incLanes="" intLanes="" shape="0.00,170.00 0.00,166.80"/>
    <junction id="c017B" type="dead_end" x="700.00" y="170.00" incLanes="c017_out_0" intLanes="" shape="700.00,166.80 700.00,170.00"/>
    <junction id="c017J" type="traffic_light" x="500.00" y="170.00" incLanes="c017_in_0" intLanes="" shape="500.00,170.00 500.00,166.80 500.00,170.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c018A" type="dead_end" x="0.00" y="180.00" incLanes="" intLanes="" shape="0.00,180.00 0.00,176.80"/>
    <junction id="c018B" type="dead_end" x="700.00" y="180.00" incLanes="c018_out_0" intLanes="" shape="700.00,176.80 700.00,180.00"/>
    <junction id="c018J" type="traffic_light" x="500.00" y="180.00" incLanes="c018_in_0" intLanes="" shape="500.00,180.00 500.00,176.80 500.00,180.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c019A" type="dead_end" x="0.00" y="190.00" incLanes="" intLanes="" shape="0.00,190.00 0.00,186.80"/>
    <junction id="c019B" type="dead_end" x="700.00" y="190.00" incLanes="c019_out_0" intLanes="" shape="700.00,186.80 700.00,190.00"/>
    <junction id="c019J" type="traffic_light" x="500.00" y="190.00" incLanes="c019_in_0" intLanes="" shape="500.00,190.00 500.00,186.80 500.00,190.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c020A" type="dead_end" x="0.00" y="200.00" incLanes="" intLanes="" shape="0.00,200.00 0.00,196.80"/>
    <junction id="c020B" type="dead_end" x="700.00" y="200.00" incLanes="c020_out_0" intLanes="" shape="700.00,196.80 700.00,200.00"/>
    <junction id="c020J" type="traffic_light" x="500.00" y="200.00" incLanes="c020_in_0" intLanes="" shape="500.00,200.00 500.00,196.80 500.00,200.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c021A" type="dead_end" x="0.00" y="210.00" incLanes="" intLanes="" shape="0.00,210.00 0.00,206.80"/>
    <junction id="c021B" type="dead_end" x="700.00" y="210.00" incLanes="c021_out_0" intLanes="" shape="700.00,206.80 700.00,210.00"/>
    <junction id="c021J" type="traffic_light" x="500.00" y="210.00" incLanes="c021_in_0" intLanes="" shape="500.00,210.00 500.00,206.80 500.00,210.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c022A" type="dead_end" x="0.00" y="220.00" incLanes="" intLanes="" shape="0.00,220.00 0.00,216.80"/>
    <junction id="c022B" type="dead_end" x="700.00" y="220.00" incLanes="c022_out_0" intLanes="" shape="700.00,216.80 700.00,220.00"/>
    <junction id="c022J" type="traffic_light" x="500.00" y="220.00" incLanes="c022_in_0" intLanes="" shape="500.00,220.00 500.00,216.80 500.00,220.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c023A" type="dead_end" x="0.00" y="230.00" incLanes="" intLanes="" shape="0.00,230.00 0.00,226.80"/>
    <junction id="c023B" type="dead_end" x="700.00" y="230.00" incLanes="c023_out_0" intLanes="" shape="700.00,226.80 700.00,230.00"/>
    <junction id="c023J" type="traffic_light" x="500.00" y="230.00" incLanes="c023_in_0" intLanes="" shape="500.00,230.00 500.00,226.80 500.00,230.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c024A" type="dead_end" x="0.00" y="240.00" incLanes="" intLanes="" shape="0.00,240.00 0.00,236.80"/>
    <junction id="c024B" type="dead_end" x="700.00" y="240.00" incLanes="c024_out_0" intLanes="" shape="700.00,236.80 700.00,240.00"/>
    <junction id="c024J" type="traffic_light" x="500.00" y="240.00" incLanes="c024_in_0" intLanes="" shape="500.00,240.00 500.00,236.80 500.00,240.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c025A" type="dead_end" x="0.00" y="250.00" incLanes="" intLanes="" shape="0.00,250.00 0.00,246.80"/>
    <junction id="c025B" type="dead_end" x="700.00" y="250.00" incLanes="c025_out_0" intLanes="" shape="700.00,246.80 700.00,250.00"/>
    <junction id="c025J" type="traffic_light" x="500.00" y="250.00" incLanes="c025_in_0" intLanes="" shape="500.00,250.00 500.00,246.80 500.00,250.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c026A" type="dead_end" x="0.00" y="260.00" incLanes="" intLanes="" shape="0.00,260.00 0.00,256.80"/>
    <junction id="c026B" type="dead_end" x="700.00" y="260.00" incLanes="c026_out_0" intLanes="" shape="700.00,256.80 700.00,260.00"/>
    <junction id="c026J" type="traffic_light" x="500.00" y="260.00" incLanes="c026_in_0" intLanes="" shape="500.00,260.00 500.00,256.80 500.00,260.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c027A" type="dead_end" x="0.00" y="270.00" incLanes="" intLanes="" shape="0.00,270.00 0.00,266.80"/>
    <junction id="c027B" type="dead_end" x="700.00" y="270.00" incLanes="c027_out_0" intLanes="" shape="700.00,266.80 700.00,270.00"/>
    <junction id="c027J" type="traffic_light" x="500.00" y="270.00" incLanes="c027_in_0" intLanes="" shape="500.00,270.00 500.00,266.80 500.00,270.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c028A" type="dead_end" x="0.00" y="280.00" incLanes="" intLanes="" shape="0.00,280.00 0.00,276.80"/>
    <junction id="c028B" type="dead_end" x="700.00" y="280.00" incLanes="c028_out_0" intLanes="" shape="700.00,276.80 700.00,280.00"/>
    <junction id="c028J" type="traffic_light" x="500.00" y="280.00" incLanes="c028_in_0" intLanes="" shape="500.00,280.00 500.00,276.80 500.00,280.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c029A" type="dead_end" x="0.00" y="290.00" incLanes="" intLanes="" shape="0.00,290.00 0.00,286.80"/>
    <junction id="c029B" type="dead_end" x="700.00" y="290.00" incLanes="c029_out_0" intLanes="" shape="700.00,286.80 700.00,290.00"/>
    <junction id="c029J" type="traffic_light" x="500.00" y="290.00" incLanes="c029_in_0" intLanes="" shape="500.00,290.00 500.00,286.80 500.00,290.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c030A" type="dead_end" x="0.00" y="300.00" incLanes="" intLanes="" shape="0.00,300.00 0.00,296.80"/>
    <junction id="c030B" type="dead_end" x="700.00" y="300.00" incLanes="c030_out_0" intLanes="" shape="700.00,296.80 700.00,300.00"/>
    <junction id="c030J" type="traffic_light" x="500.00" y="300.00" incLanes="c030_in_0" intLanes="" shape="500.00,300.00 500.00,296.80 500.00,300.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c031A" type="dead_end" x="0.00" y="310.00" incLanes="" intLanes="" shape="0.00,310.00 0.00,306.80"/>
    <junction id="c031B" type="dead_end" x="700.00" y="310.00" incLanes="c031_out_0" intLanes="" shape="700.00,306.80 700.00,310.00"/>
    <junction id="c031J" type="traffic_light" x="500.00" y="310.00" incLanes="c031_in_0" intLanes="" shape="500.00,310.00 500.00,306.80 500.00,310.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c032A" type="dead_end" x="0.00" y="320.00" incLanes="" intLanes="" shape="0.00,320.00 0.00,316.80"/>
    <junction id="c032B" type="dead_end" x="700.00" y="320.00" incLanes="c032_out_0" intLanes="" shape="700.00,316.80 700.00,320.00"/>
    <junction id="c032J" type="traffic_light" x="500.00" y="320.00" incLanes="c032_in_0" intLanes="" shape="500.00,320.00 500.00,316.80 500.00,320.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c033A" type="dead_end" x="0.00" y="330.00" incLanes="" intLanes="" shape="0.00,330.00 0.00,326.80"/>
    <junction id="c033B" type="dead_end" x="700.00" y="330.00" incLanes="c033_out_0" intLanes="" shape="700.00,326.80 700.00,330.00"/>
    <junction id="c033J" type="traffic_light" x="500.00" y="330.00" incLanes="c033_in_0" intLanes="" shape="500.00,330.00 500.00,326.80 500.00,330.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c034A" type="dead_end" x="0.00" y="340.00" incLanes="" intLanes="" shape="0.00,340.00 0.00,336.80"/>
    <junction id="c034B" type="dead_end" x="700.00" y="340.00" incLanes="c034_out_0" intLanes="" shape="700.00,336.80 700.00,340.00"/>
    <junction id="c034J" type="traffic_light" x="500.00" y="340.00" incLanes="c034_in_0" intLanes="" shape="500.00,340.00 500.00,336.80 500.00,340.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c035A" type="dead_end" x="0.00" y="350.00" incLanes="" intLanes="" shape="0.00,350.00 0.00,346.80"/>
    <junction id="c035B" type="dead_end" x="700.00" y="350.00" incLanes="c035_out_0" intLanes="" shape="700.00,346.80 700.00,350.00"/>
    <junction id="c035J" type="traffic_light" x="500.00" y="350.00" incLanes="c035_in_0" intLanes="" shape="500.00,350.00 500.00,346.80 500.00,350.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c036A" type="dead_end" x="0.00" y="360.00" incLanes="" intLanes="" shape="0.00,360.00 0.00,356.80"/>
    <junction id="c036B" type="dead_end" x="700.00" y="360.00" incLanes="c036_out_0" intLanes="" shape="700.00,356.80 700.00,360.00"/>
    <junction id="c036J" type="traffic_light" x="500.00" y="360.00" incLanes="c036_in_0" intLanes="" shape="500.00,360.00 500.00,356.80 500.00,360.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c037A" type="dead_end" x="0.00" y="370.00" incLanes="" intLanes="" shape="0.00,370.00 0.00,366.80"/>
    <junction id="c037B" type="dead_end" x="700.00" y="370.00" incLanes="c037_out_0" intLanes="" shape="700.00,366.80 700.00,370.00"/>
    <junction id="c037J" type="traffic_light" x="500.00" y="370.00" incLanes="c037_in_0" intLanes="" shape="500.00,370.00 500.00,366.80 500.00,370.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c038A" type="dead_end" x="0.00" y="380.00" incLanes="" intLanes="" shape="0.00,380.00 0.00,376.80"/>
    <junction id="c038B" type="dead_end" x="700.00" y="380.00" incLanes="c038_out_0" intLanes="" shape="700.00,376.80 700.00,380.00"/>
    <junction id="c038J" type="traffic_light" x="500.00" y="380.00" incLanes="c038_in_0" intLanes="" shape="500.00,380.00 500.00,376.80 500.00,380.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c039A" type="dead_end" x="0.00" y="390.00" incLanes="" intLanes="" shape="0.00,390.00 0.00,386.80"/>
    <junction id="c039B" type="dead_end" x="700.00" y="390.00" incLanes="c039_out_0" intLanes="" shape="700.00,386.80 700.00,390.00"/>
    <junction id="c039J" type="traffic_light" x="500.00" y="390.00" incLanes="c039_in_0" intLanes="" shape="500.00,390.00 500.00,386.80 500.00,390.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c040A" type="dead_end" x="0.00" y="400.00" incLanes="" intLanes="" shape="0.00,400.00 0.00,396.80"/>
    <junction id="c040B" type="dead_end" x="700.00" y="400.00" incLanes="c040_out_0" intLanes="" shape="700.00,396.80 700.00,400.00"/>
    <junction id="c040J" type="traffic_light" x="500.00" y="400.00" incLanes="c040_in_0" intLanes="" shape="500.00,400.00 500.00,396.80 500.00,400.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c041A" type="dead_end" x="0.00" y="410.00" incLanes="" intLanes="" shape="0.00,410.00 0.00,406.80"/>
    <junction id="c041B" type="dead_end" x="700.00" y="410.00" incLanes="c041_out_0" intLanes="" shape="700.00,406.80 700.00,410.00"/>
    <junction id="c041J" type="traffic_light" x="500.00" y="410.00" incLanes="c041_in_0" intLanes="" shape="500.00,410.00 500.00,406.80 500.00,410.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c042A" type="dead_end" x="0.00" y="420.00" incLanes="" intLanes="" shape="0.00,420.00 0.00,416.80"/>
    <junction id="c042B" type="dead_end" x="700.00" y="420.00" incLanes="c042_out_0" intLanes="" shape="700.00,416.80 700.00,420.00"/>
    <junction id="c042J" type="traffic_light" x="500.00" y="420.00" incLanes="c042_in_0" intLanes="" shape="500.00,420.00 500.00,416.80 500.00,420.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c043A" type="dead_end" x="0.00" y="430.00" incLanes="" intLanes="" shape="0.00,430.00 0.00,426.80"/>
    <junction id="c043B" type="dead_end" x="700.00" y="430.00" incLanes="c043_out_0" intLanes="" shape="700.00,426.80 700.00,430.00"/>
    <junction id="c043J" type="traffic_light" x="500.00" y="430.00" incLanes="c043_in_0" intLanes="" shape="500.00,430.00 500.00,426.80 500.00,430.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c044A" type="dead_end" x="0.00" y="440.00" incLanes="" intLanes="" shape="0.00,440.00 0.00,436.80"/>
    <junction id="c044B" type="dead_end" x="700.00" y="440.00" incLanes="c044_out_0" intLanes="" shape="700.00,436.80 700.00,440.00"/>
    <junction id="c044J" type="traffic_light" x="500.00" y="440.00" incLanes="c044_in_0" intLanes="" shape="500.00,440.00 500.00,436.80 500.00,440.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c045A" type="dead_end" x="0.00" y="450.00" incLanes="" intLanes="" shape="0.00,450.00 0.00,446.80"/>
    <junction id="c045B" type="dead_end" x="700.00" y="450.00" incLanes="c045_out_0" intLanes="" shape="700.00,446.80 700.00,450.00"/>
    <junction id="c045J" type="traffic_light" x="500.00" y="450.00" incLanes="c045_in_0" intLanes="" shape="500.00,450.00 500.00,446.80 500.00,450.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c046A" type="dead_end" x="0.00" y="460.00" incLanes="" intLanes="" shape="0.00,460.00 0.00,456.80"/>
    <junction id="c046B" type="dead_end" x="700.00" y="460.00" incLanes="c046_out_0" intLanes="" shape="700.00,456.80 700.00,460.00"/>
    <junction id="c046J" type="traffic_light" x="500.00" y="460.00" incLanes="c046_in_0" intLanes="" shape="500.00,460.00 500.00,456.80 500.00,460.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c047A" type="dead_end" x="0.00" y="470.00" incLanes="" intLanes="" shape="0.00,470.00 0.00,466.80"/>
    <junction id="c047B" type="dead_end" x="700.00" y="470.00" incLanes="c047_out_0" intLanes="" shape="700.00,466.80 700.00,470.00"/>
    <junction id="c047J" type="traffic_light" x="500.00" y="470.00" incLanes="c047_in_0" intLanes="" shape="500.00,470.00 500.00,466.80 500.00,470.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c048A" type="dead_end" x="0.00" y="480.00" incLanes="" intLanes="" shape="0.00,480.00 0.00,476.80"/>
    <junction id="c048B" type="dead_end" x="700.00" y="480.00" incLanes="c048_out_0" intLanes="" shape="700.00,476.80 700.00,480.00"/>
    <junction id="c048J" type="traffic_light" x="500.00" y="480.00" incLanes="c048_in_0" intLanes="" shape="500.00,480.00 500.00,476.80 500.00,480.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c049A" type="dead_end" x="0.00" y="490.00" incLanes="" intLanes="" shape="0.00,490.00 0.00,486.80"/>
    <junction id="c049B" type="dead_end" x="700.00" y="490.00" incLanes="c049_out_0" intLanes="" shape="700.00,486.80 700.00,490.00"/>
    <junction id="c049J" type="traffic_light" x="500.00" y="490.00" incLanes="c049_in_0" intLanes="" shape="500.00,490.00 500.00,486.80 500.00,490.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c050A" type="dead_end" x="0.00" y="500.00" incLanes="" intLanes="" shape="0.00,500.00 0.00,496.80"/>
    <junction id="c050B" type="dead_end" x="700.00" y="500.00" incLanes="c050_out_0" intLanes="" shape="700.00,496.80 700.00,500.00"/>
    <junction id="c050J" type="traffic_light" x="500.00" y="500.00" incLanes="c050_in_0" intLanes="" shape="500.00,500.00 500.00,496.80 500.00,500.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c051A" type="dead_end" x="0.00" y="510.00" incLanes="" intLanes="" shape="0.00,510.00 0.00,506.80"/>
    <junction id="c051B" type="dead_end" x="700.00" y="510.00" incLanes="c051_out_0" intLanes="" shape="700.00,506.80 700.00,510.00"/>
    <junction id="c051J" type="traffic_light" x="500.00" y="510.00" incLanes="c051_in_0" intLanes="" shape="500.00,510.00 500.00,506.80 500.00,510.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c052A" type="dead_end" x="0.00" y="520.00" incLanes="" intLanes="" shape="0.00,520.00 0.00,516.80"/>
    <junction id="c052B" type="dead_end" x="700.00" y="520.00" incLanes="c052_out_0" intLanes="" shape="700.00,516.80 700.00,520.00"/>
    <junction id="c052J" type="traffic_light" x="500.00" y="520.00" incLanes="c052_in_0" intLanes="" shape="500.00,520.00 500.00,516.80 500.00,520.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c053A" type="dead_end" x="0.00" y="530.00" incLanes="" intLanes="" shape="0.00,530.00 0.00,526.80"/>
    <junction id="c053B" type="dead_end" x="700.00" y="530.00" incLanes="c053_out_0" intLanes="" shape="700.00,526.80 700.00,530.00"/>
    <junction id="c053J" type="traffic_light" x="500.00" y="530.00" incLanes="c053_in_0" intLanes="" shape="500.00,530.00 500.00,526.80 500.00,530.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c054A" type="dead_end" x="0.00" y="540.00" incLanes="" intLanes="" shape="0.00,540.00 0.00,536.80"/>
    <junction id="c054B" type="dead_end" x="700.00" y="540.00" incLanes="c054_out_0" intLanes="" shape="700.00,536.80 700.00,540.00"/>
    <junction id="c054J" type="traffic_light" x="500.00" y="540.00" incLanes="c054_in_0" intLanes="" shape="500.00,540.00 500.00,536.80 500.00,540.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c055A" type="dead_end" x="0.00" y="550.00" incLanes="" intLanes="" shape="0.00,550.00 0.00,546.80"/>
    <junction id="c055B" type="dead_end" x="700.00" y="550.00" incLanes="c055_out_0" intLanes="" shape="700.00,546.80 700.00,550.00"/>
    <junction id="c055J" type="traffic_light" x="500.00" y="550.00" incLanes="c055_in_0" intLanes="" shape="500.00,550.00 500.00,546.80 500.00,550.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c056A" type="dead_end" x="0.00" y="560.00" incLanes="" intLanes="" shape="0.00,560.00 0.00,556.80"/>
    <junction id="c056B" type="dead_end" x="700.00" y="560.00" incLanes="c056_out_0" intLanes="" shape="700.00,556.80 700.00,560.00"/>
    <junction id="c056J" type="traffic_light" x="500.00" y="560.00" incLanes="c056_in_0" intLanes="" shape="500.00,560.00 500.00,556.80 500.00,560.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c057A" type="dead_end" x="0.00" y="570.00" incLanes="" intLanes="" shape="0.00,570.00 0.00,566.80"/>
    <junction id="c057B" type="dead_end" x="700.00" y="570.00" incLanes="c057_out_0" intLanes="" shape="700.00,566.80 700.00,570.00"/>
    <junction id="c057J" type="traffic_light" x="500.00" y="570.00" incLanes="c057_in_0" intLanes="" shape="500.00,570.00 500.00,566.80 500.00,570.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c058A" type="dead_end" x="0.00" y="580.00" incLanes="" intLanes="" shape="0.00,580.00 0.00,576.80"/>
    <junction id="c058B" type="dead_end" x="700.00" y="580.00" incLanes="c058_out_0" intLanes="" shape="700.00,576.80 700.00,580.00"/>
    <junction id="c058J" type="traffic_light" x="500.00" y="580.00" incLanes="c058_in_0" intLanes="" shape="500.00,580.00 500.00,576.80 500.00,580.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c059A" type="dead_end" x="0.00" y="590.00" incLanes="" intLanes="" shape="0.00,590.00 0.00,586.80"/>
    <junction id="c059B" type="dead_end" x="700.00" y="590.00" incLanes="c059_out_0" intLanes="" shape="700.00,586.80 700.00,590.00"/>
    <junction id="c059J" type="traffic_light" x="500.00" y="590.00" incLanes="c059_in_0" intLanes="" shape="500.00,590.00 500.00,586.80 500.00,590.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c060A" type="dead_end" x="0.00" y="600.00" incLanes="" intLanes="" shape="0.00,600.00 0.00,596.80"/>
    <junction id="c060B" type="dead_end" x="700.00" y="600.00" incLanes="c060_out_0" intLanes="" shape="700.00,596.80 700.00,600.00"/>
    <junction id="c060J" type="traffic_light" x="500.00" y="600.00" incLanes="c060_in_0" intLanes="" shape="500.00,600.00 500.00,596.80 500.00,600.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c061A" type="dead_end" x="0.00" y="610.00" incLanes="" intLanes="" shape="0.00,610.00 0.00,606.80"/>
    <junction id="c061B" type="dead_end" x="700.00" y="610.00" incLanes="c061_out_0" intLanes="" shape="700.00,606.80 700.00,610.00"/>
    <junction id="c061J" type="traffic_light" x="500.00" y="610.00" incLanes="c061_in_0" intLanes="" shape="500.00,610.00 500.00,606.80 500.00,610.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c062A" type="dead_end" x="0.00" y="620.00" incLanes="" intLanes="" shape="0.00,620.00 0.00,616.80"/>
    <junction id="c062B" type="dead_end" x="700.00" y="620.00" incLanes="c062_out_0" intLanes="" shape="700.00,616.80 700.00,620.00"/>
    <junction id="c062J" type="traffic_light" x="500.00" y="620.00" incLanes="c062_in_0" intLanes="" shape="500.00,620.00 500.00,616.80 500.00,620.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c063A" type="dead_end" x="0.00" y="630.00" incLanes="" intLanes="" shape="0.00,630.00 0.00,626.80"/>
    <junction id="c063B" type="dead_end" x="700.00" y="630.00" incLanes="c063_out_0" intLanes="" shape="700.00,626.80 700.00,630.00"/>
    <junction id="c063J" type="traffic_light" x="500.00" y="630.00" incLanes="c063_in_0" intLanes="" shape="500.00,630.00 500.00,626.80 500.00,630.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c064A" type="dead_end" x="0.00" y="640.00" incLanes="" intLanes="" shape="0.00,640.00 0.00,636.80"/>
    <junction id="c064B" type="dead_end" x="700.00" y="640.00" incLanes="c064_out_0" intLanes="" shape="700.00,636.80 700.00,640.00"/>
    <junction id="c064J" type="traffic_light" x="500.00" y="640.00" incLanes="c064_in_0" intLanes="" shape="500.00,640.00 500.00,636.80 500.00,640.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c065A" type="dead_end" x="0.00" y="650.00" incLanes="" intLanes="" shape="0.00,650.00 0.00,646.80"/>
    <junction id="c065B" type="dead_end" x="700.00" y="650.00" incLanes="c065_out_0" intLanes="" shape="700.00,646.80 700.00,650.00"/>
    <junction id="c065J" type="traffic_light" x="500.00" y="650.00" incLanes="c065_in_0" intLanes="" shape="500.00,650.00 500.00,646.80 500.00,650.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c066A" type="dead_end" x="0.00" y="660.00" incLanes="" intLanes="" shape="0.00,660.00 0.00,656.80"/>
    <junction id="c066B" type="dead_end" x="700.00" y="660.00" incLanes="c066_out_0" intLanes="" shape="700.00,656.80 700.00,660.00"/>
    <junction id="c066J" type="traffic_light" x="500.00" y="660.00" incLanes="c066_in_0" intLanes="" shape="500.00,660.00 500.00,656.80 500.00,660.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c067A" type="dead_end" x="0.00" y="670.00" incLanes="" intLanes="" shape="0.00,670.00 0.00,666.80"/>
    <junction id="c067B" type="dead_end" x="700.00" y="670.00" incLanes="c067_out_0" intLanes="" shape="700.00,666.80 700.00,670.00"/>
    <junction id="c067J" type="traffic_light" x="500.00" y="670.00" incLanes="c067_in_0" intLanes="" shape="500.00,670.00 500.00,666.80 500.00,670.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c068A" type="dead_end" x="0.00" y="680.00" incLanes="" intLanes="" shape="0.00,680.00 0.00,676.80"/>
    <junction id="c068B" type="dead_end" x="700.00" y="680.00" incLanes="c068_out_0" intLanes="" shape="700.00,676.80 700.00,680.00"/>
    <junction id="c068J" type="traffic_light" x="500.00" y="680.00" incLanes="c068_in_0" intLanes="" shape="500.00,680.00 500.00,676.80 500.00,680.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c069A" type="dead_end" x="0.00" y="690.00" incLanes="" intLanes="" shape="0.00,690.00 0.00,686.80"/>
    <junction id="c069B" type="dead_end" x="700.00" y="690.00" incLanes="c069_out_0" intLanes="" shape="700.00,686.80 700.00,690.00"/>
    <junction id="c069J" type="traffic_light" x="500.00" y="690.00" incLanes="c069_in_0" intLanes="" shape="500.00,690.00 500.00,686.80 500.00,690.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c070A" type="dead_end" x="0.00" y="700.00" incLanes="" intLanes="" shape="0.00,700.00 0.00,696.80"/>
    <junction id="c070B" type="dead_end" x="700.00" y="700.00" incLanes="c070_out_0" intLanes="" shape="700.00,696.80 700.00,700.00"/>
    <junction id="c070J" type="traffic_light" x="500.00" y="700.00" incLanes="c070_in_0" intLanes="" shape="500.00,700.00 500.00,696.80 500.00,700.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c071A" type="dead_end" x="0.00" y="710.00" incLanes="" intLanes="" shape="0.00,710.00 0.00,706.80"/>
    <junction id="c071B" type="dead_end" x="700.00" y="710.00" incLanes="c071_out_0" intLanes="" shape="700.00,706.80 700.00,710.00"/>
    <junction id="c071J" type="traffic_light" x="500.00" y="710.00" incLanes="c071_in_0" intLanes="" shape="500.00,710.00 500.00,706.80 500.00,710.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c072A" type="dead_end" x="0.00" y="720.00" incLanes="" intLanes="" shape="0.00,720.00 0.00,716.80"/>
    <junction id="c072B" type="dead_end" x="700.00" y="720.00" incLanes="c072_out_0" intLanes="" shape="700.00,716.80 700.00,720.00"/>
    <junction id="c072J" type="traffic_light" x="500.00" y="720.00" incLanes="c072_in_0" intLanes="" shape="500.00,720.00 500.00,716.80 500.00,720.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c073A" type="dead_end" x="0.00" y="730.00" incLanes="" intLanes="" shape="0.00,730.00 0.00,726.80"/>
    <junction id="c073B" type="dead_end" x="700.00" y="730.00" incLanes="c073_out_0" intLanes="" shape="700.00,726.80 700.00,730.00"/>
    <junction id="c073J" type="traffic_light" x="500.00" y="730.00" incLanes="c073_in_0" intLanes="" shape="500.00,730.00 500.00,726.80 500.00,730.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c074A" type="dead_end" x="0.00" y="740.00" incLanes="" intLanes="" shape="0.00,740.00 0.00,736.80"/>
    <junction id="c074B" type="dead_end" x="700.00" y="740.00" incLanes="c074_out_0" intLanes="" shape="700.00,736.80 700.00,740.00"/>
    <junction id="c074J" type="traffic_light" x="500.00" y="740.00" incLanes="c074_in_0" intLanes="" shape="500.00,740.00 500.00,736.80 500.00,740.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c075A" type="dead_end" x="0.00" y="750.00" incLanes="" intLanes="" shape="0.00,750.00 0.00,746.80"/>
    <junction id="c075B" type="dead_end" x="700.00" y="750.00" incLanes="c075_out_0" intLanes="" shape="700.00,746.80 700.00,750.00"/>
    <junction id="c075J" type="traffic_light" x="500.00" y="750.00" incLanes="c075_in_0" intLanes="" shape="500.00,750.00 500.00,746.80 500.00,750.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c076A" type="dead_end" x="0.00" y="760.00" incLanes="" intLanes="" shape="0.00,760.00 0.00,756.80"/>
    <junction id="c076B" type="dead_end" x="700.00" y="760.00" incLanes="c076_out_0" intLanes="" shape="700.00,756.80 700.00,760.00"/>
    <junction id="c076J" type="traffic_light" x="500.00" y="760.00" incLanes="c076_in_0" intLanes="" shape="500.00,760.00 500.00,756.80 500.00,760.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c077A" type="dead_end" x="0.00" y="770.00" incLanes="" intLanes="" shape="0.00,770.00 0.00,766.80"/>
    <junction id="c077B" type="dead_end" x="700.00" y="770.00" incLanes="c077_out_0" intLanes="" shape="700.00,766.80 700.00,770.00"/>
    <junction id="c077J" type="traffic_light" x="500.00" y="770.00" incLanes="c077_in_0" intLanes="" shape="500.00,770.00 500.00,766.80 500.00,770.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c078A" type="dead_end" x="0.00" y="780.00" incLanes="" intLanes="" shape="0.00,780.00 0.00,776.80"/>
    <junction id="c078B" type="dead_end" x="700.00" y="780.00" incLanes="c078_out_0" intLanes="" shape="700.00,776.80 700.00,780.00"/>
    <junction id="c078J" type="traffic_light" x="500.00" y="780.00" incLanes="c078_in_0" intLanes="" shape="500.00,780.00 500.00,776.80 500.00,780.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c079A" type="dead_end" x="0.00" y="790.00" incLanes="" intLanes="" shape="0.00,790.00 0.00,786.80"/>
    <junction id="c079B" type="dead_end" x="700.00" y="790.00" incLanes="c079_out_0" intLanes="" shape="700.00,786.80 700.00,790.00"/>
    <junction id="c079J" type="traffic_light" x="500.00" y="790.00" incLanes="c079_in_0" intLanes="" shape="500.00,790.00 500.00,786.80 500.00,790.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c080A" type="dead_end" x="0.00" y="800.00" incLanes="" intLanes="" shape="0.00,800.00 0.00,796.80"/>
    <junction id="c080B" type="dead_end" x="700.00" y="800.00" incLanes="c080_out_0" intLanes="" shape="700.00,796.80 700.00,800.00"/>
    <junction id="c080J" type="traffic_light" x="500.00" y="800.00" incLanes="c080_in_0" intLanes="" shape="500.00,800.00 500.00,796.80 500.00,800.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c081A" type="dead_end" x="0.00" y="810.00" incLanes="" intLanes="" shape="0.00,810.00 0.00,806.80"/>
    <junction id="c081B" type="dead_end" x="700.00" y="810.00" incLanes="c081_out_0" intLanes="" shape="700.00,806.80 700.00,810.00"/>
    <junction id="c081J" type="traffic_light" x="500.00" y="810.00" incLanes="c081_in_0" intLanes="" shape="500.00,810.00 500.00,806.80 500.00,810.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c082A" type="dead_end" x="0.00" y="820.00" incLanes="" intLanes="" shape="0.00,820.00 0.00,816.80"/>
    <junction id="c082B" type="dead_end" x="700.00" y="820.00" incLanes="c082_out_0" intLanes="" shape="700.00,816.80 700.00,820.00"/>
    <junction id="c082J" type="traffic_light" x="500.00" y="820.00" incLanes="c082_in_0" intLanes="" shape="500.00,820.00 500.00,816.80 500.00,820.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c083A" type="dead_end" x="0.00" y="830.00" incLanes="" intLanes="" shape="0.00,830.00 0.00,826.80"/>
    <junction id="c083B" type="dead_end" x="700.00" y="830.00" incLanes="c083_out_0" intLanes="" shape="700.00,826.80 700.00,830.00"/>
    <junction id="c083J" type="traffic_light" x="500.00" y="830.00" incLanes="c083_in_0" intLanes="" shape="500.00,830.00 500.00,826.80 500.00,830.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c084A" type="dead_end" x="0.00" y="840.00" incLanes="" intLanes="" shape="0.00,840.00 0.00,836.80"/>
    <junction id="c084B" type="dead_end" x="700.00" y="840.00" incLanes="c084_out_0" intLanes="" shape="700.00,836.80 700.00,840.00"/>
    <junction id="c084J" type="traffic_light" x="500.00" y="840.00" incLanes="c084_in_0" intLanes="" shape="500.00,840.00 500.00,836.80 500.00,840.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c085A" type="dead_end" x="0.00" y="850.00" incLanes="" intLanes="" shape="0.00,850.00 0.00,846.80"/>
    <junction id="c085B" type="dead_end" x="700.00" y="850.00" incLanes="c085_out_0" intLanes="" shape="700.00,846.80 700.00,850.00"/>
    <junction id="c085J" type="traffic_light" x="500.00" y="850.00" incLanes="c085_in_0" intLanes="" shape="500.00,850.00 500.00,846.80 500.00,850.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c086A" type="dead_end" x="0.00" y="860.00" incLanes="" intLanes="" shape="0.00,860.00 0.00,856.80"/>
    <junction id="c086B" type="dead_end" x="700.00" y="860.00" incLanes="c086_out_0" intLanes="" shape="700.00,856.80 700.00,860.00"/>
    <junction id="c086J" type="traffic_light" x="500.00" y="860.00" incLanes="c086_in_0" intLanes="" shape="500.00,860.00 500.00,856.80 500.00,860.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c087A" type="dead_end" x="0.00" y="870.00" incLanes="" intLanes="" shape="0.00,870.00 0.00,866.80"/>
    <junction id="c087B" type="dead_end" x="700.00" y="870.00" incLanes="c087_out_0" intLanes="" shape="700.00,866.80 700.00,870.00"/>
    <junction id="c087J" type="traffic_light" x="500.00" y="870.00" incLanes="c087_in_0" intLanes="" shape="500.00,870.00 500.00,866.80 500.00,870.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c088A" type="dead_end" x="0.00" y="880.00" incLanes="" intLanes="" shape="0.00,880.00 0.00,876.80"/>
    <junction id="c088B" type="dead_end" x="700.00" y="880.00" incLanes="c088_out_0" intLanes="" shape="700.00,876.80 700.00,880.00"/>
    <junction id="c088J" type="traffic_light" x="500.00" y="880.00" incLanes="c088_in_0" intLanes="" shape="500.00,880.00 500.00,876.80 500.00,880.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c089A" type="dead_end" x="0.00" y="890.00" incLanes="" intLanes="" shape="0.00,890.00 0.00,886.80"/>
    <junction id="c089B" type="dead_end" x="700.00" y="890.00" incLanes="c089_out_0" intLanes="" shape="700.00,886.80 700.00,890.00"/>
    <junction id="c089J" type="traffic_light" x="500.00" y="890.00" incLanes="c089_in_0" intLanes="" shape="500.00,890.00 500.00,886.80 500.00,890.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c090A" type="dead_end" x="0.00" y="900.00" incLanes="" intLanes="" shape="0.00,900.00 0.00,896.80"/>
    <junction id="c090B" type="dead_end" x="700.00" y="900.00" incLanes="c090_out_0" intLanes="" shape="700.00,896.80 700.00,900.00"/>
    <junction id="c090J" type="traffic_light" x="500.00" y="900.00" incLanes="c090_in_0" intLanes="" shape="500.00,900.00 500.00,896.80 500.00,900.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c091A" type="dead_end" x="0.00" y="910.00" incLanes="" intLanes="" shape="0.00,910.00 0.00,906.80"/>
    <junction id="c091B" type="dead_end" x="700.00" y="910.00" incLanes="c091_out_0" intLanes="" shape="700.00,906.80 700.00,910.00"/>
    <junction id="c091J" type="traffic_light" x="500.00" y="910.00" incLanes="c091_in_0" intLanes="" shape="500.00,910.00 500.00,906.80 500.00,910.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c092A" type="dead_end" x="0.00" y="920.00" incLanes="" intLanes="" shape="0.00,920.00 0.00,916.80"/>
    <junction id="c092B" type="dead_end" x="700.00" y="920.00" incLanes="c092_out_0" intLanes="" shape="700.00,916.80 700.00,920.00"/>
    <junction id="c092J" type="traffic_light" x="500.00" y="920.00" incLanes="c092_in_0" intLanes="" shape="500.00,920.00 500.00,916.80 500.00,920.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c093A" type="dead_end" x="0.00" y="930.00" incLanes="" intLanes="" shape="0.00,930.00 0.00,926.80"/>
    <junction id="c093B" type="dead_end" x="700.00" y="930.00" incLanes="c093_out_0" intLanes="" shape="700.00,926.80 700.00,930.00"/>
    <junction id="c093J" type="traffic_light" x="500.00" y="930.00" incLanes="c093_in_0" intLanes="" shape="500.00,930.00 500.00,926.80 500.00,930.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c094A" type="dead_end" x="0.00" y="940.00" incLanes="" intLanes="" shape="0.00,940.00 0.00,936.80"/>
    <junction id="c094B" type="dead_end" x="700.00" y="940.00" incLanes="c094_out_0" intLanes="" shape="700.00,936.80 700.00,940.00"/>
    <junction id="c094J" type="traffic_light" x="500.00" y="940.00" incLanes="c094_in_0" intLanes="" shape="500.00,940.00 500.00,936.80 500.00,940.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c095A" type="dead_end" x="0.00" y="950.00" incLanes="" intLanes="" shape="0.00,950.00 0.00,946.80"/>
    <junction id="c095B" type="dead_end" x="700.00" y="950.00" incLanes="c095_out_0" intLanes="" shape="700.00,946.80 700.00,950.00"/>
    <junction id="c095J" type="traffic_light" x="500.00" y="950.00" incLanes="c095_in_0" intLanes="" shape="500.00,950.00 500.00,946.80 500.00,950.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c096A" type="dead_end" x="0.00" y="960.00" incLanes="" intLanes="" shape="0.00,960.00 0.00,956.80"/>
    <junction id="c096B" type="dead_end" x="700.00" y="960.00" incLanes="c096_out_0" intLanes="" shape="700.00,956.80 700.00,960.00"/>
    <junction id="c096J" type="traffic_light" x="500.00" y="960.00" incLanes="c096_in_0" intLanes="" shape="500.00,960.00 500.00,956.80 500.00,960.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c097A" type="dead_end" x="0.00" y="970.00" incLanes="" intLanes="" shape="0.00,970.00 0.00,966.80"/>
    <junction id="c097B" type="dead_end" x="700.00" y="970.00" incLanes="c097_out_0" intLanes="" shape="700.00,966.80 700.00,970.00"/>
    <junction id="c097J" type="traffic_light" x="500.00" y="970.00" incLanes="c097_in_0" intLanes="" shape="500.00,970.00 500.00,966.80 500.00,970.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c098A" type="dead_end" x="0.00" y="980.00" incLanes="" intLanes="" shape="0.00,980.00 0.00,976.80"/>
    <junction id="c098B" type="dead_end" x="700.00" y="980.00" incLanes="c098_out_0" intLanes="" shape="700.00,976.80 700.00,980.00"/>
    <junction id="c098J" type="traffic_light" x="500.00" y="980.00" incLanes="c098_in_0" intLanes="" shape="500.00,980.00 500.00,976.80 500.00,980.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c099A" type="dead_end" x="0.00" y="990.00" incLanes="" intLanes="" shape="0.00,990.00 0.00,986.80"/>
    <junction id="c099B" type="dead_end" x="700.00" y="990.00" incLanes="c099_out_0" intLanes="" shape="700.00,986.80 700.00,990.00"/>
    <junction id="c099J" type="traffic_light" x="500.00" y="990.00" incLanes="c099_in_0" intLanes="" shape="500.00,990.00 500.00,986.80 500.00,990.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c100A" type="dead_end" x="0.00" y="1000.00" incLanes="" intLanes="" shape="0.00,1000.00 0.00,996.80"/>
    <junction id="c100B" type="dead_end" x="700.00" y="1000.00" incLanes="c100_out_0" intLanes="" shape="700.00,996.80 700.00,1000.00"/>
    <junction id="c100J" type="traffic_light" x="500.00" y="1000.00" incLanes="c100_in_0" intLanes="" shape="500.00,1000.00 500.00,996.80 500.00,1000.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c101A" type="dead_end" x="0.00" y="1010.00" incLanes="" intLanes="" shape="0.00,1010.00 0.00,1006.80"/>
    <junction id="c101B" type="dead_end" x="700.00" y="1010.00" incLanes="c101_out_0" intLanes="" shape="700.00,1006.80 700.00,1010.00"/>
    <junction id="c101J" type="traffic_light" x="500.00" y="1010.00" incLanes="c101_in_0" intLanes="" shape="500.00,1010.00 500.00,1006.80 500.00,1010.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c102A" type="dead_end" x="0.00" y="1020.00" incLanes="" intLanes="" shape="0.00,1020.00 0.00,1016.80"/>
    <junction id="c102B" type="dead_end" x="700.00" y="1020.00" incLanes="c102_out_0" intLanes="" shape="700.00,1016.80 700.00,1020.00"/>
    <junction id="c102J" type="traffic_light" x="500.00" y="1020.00" incLanes="c102_in_0" intLanes="" shape="500.00,1020.00 500.00,1016.80 500.00,1020.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c103A" type="dead_end" x="0.00" y="1030.00" incLanes="" intLanes="" shape="0.00,1030.00 0.00,1026.80"/>
    <junction id="c103B" type="dead_end" x="700.00" y="1030.00" incLanes="c103_out_0" intLanes="" shape="700.00,1026.80 700.00,1030.00"/>
    <junction id="c103J" type="traffic_light" x="500.00" y="1030.00" incLanes="c103_in_0" intLanes="" shape="500.00,1030.00 500.00,1026.80 500.00,1030.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c104A" type="dead_end" x="0.00" y="1040.00" incLanes="" intLanes="" shape="0.00,1040.00 0.00,1036.80"/>
    <junction id="c104B" type="dead_end" x="700.00" y="1040.00" incLanes="c104_out_0" intLanes="" shape="700.00,1036.80 700.00,1040.00"/>
    <junction id="c104J" type="traffic_light" x="500.00" y="1040.00" incLanes="c104_in_0" intLanes="" shape="500.00,1040.00 500.00,1036.80 500.00,1040.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c105A" type="dead_end" x="0.00" y="1050.00" incLanes="" intLanes="" shape="0.00,1050.00 0.00,1046.80"/>
    <junction id="c105B" type="dead_end" x="700.00" y="1050.00" incLanes="c105_out_0" intLanes="" shape="700.00,1046.80 700.00,1050.00"/>
    <junction id="c105J" type="traffic_light" x="500.00" y="1050.00" incLanes="c105_in_0" intLanes="" shape="500.00,1050.00 500.00,1046.80 500.00,1050.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c106A" type="dead_end" x="0.00" y="1060.00" incLanes="" intLanes="" shape="0.00,1060.00 0.00,1056.80"/>
    <junction id="c106B" type="dead_end" x="700.00" y="1060.00" incLanes="c106_out_0" intLanes="" shape="700.00,1056.80 700.00,1060.00"/>
    <junction id="c106J" type="traffic_light" x="500.00" y="1060.00" incLanes="c106_in_0" intLanes="" shape="500.00,1060.00 500.00,1056.80 500.00,1060.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c107A" type="dead_end" x="0.00" y="1070.00" incLanes="" intLanes="" shape="0.00,1070.00 0.00,1066.80"/>
    <junction id="c107B" type="dead_end" x="700.00" y="1070.00" incLanes="c107_out_0" intLanes="" shape="700.00,1066.80 700.00,1070.00"/>
    <junction id="c107J" type="traffic_light" x="500.00" y="1070.00" incLanes="c107_in_0" intLanes="" shape="500.00,1070.00 500.00,1066.80 500.00,1070.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c108A" type="dead_end" x="0.00" y="1080.00" incLanes="" intLanes="" shape="0.00,1080.00 0.00,1076.80"/>
    <junction id="c108B" type="dead_end" x="700.00" y="1080.00" incLanes="c108_out_0" intLanes="" shape="700.00,1076.80 700.00,1080.00"/>
    <junction id="c108J" type="traffic_light" x="500.00" y="1080.00" incLanes="c108_in_0" intLanes="" shape="500.00,1080.00 500.00,1076.80 500.00,1080.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c109A" type="dead_end" x="0.00" y="1090.00" incLanes="" intLanes="" shape="0.00,1090.00 0.00,1086.80"/>
    <junction id="c109B" type="dead_end" x="700.00" y="1090.00" incLanes="c109_out_0" intLanes="" shape="700.00,1086.80 700.00,1090.00"/>
    <junction id="c109J" type="traffic_light" x="500.00" y="1090.00" incLanes="c109_in_0" intLanes="" shape="500.00,1090.00 500.00,1086.80 500.00,1090.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c110A" type="dead_end" x="0.00" y="1100.00" incLanes="" intLanes="" shape="0.00,1100.00 0.00,1096.80"/>
    <junction id="c110B" type="dead_end" x="700.00" y="1100.00" incLanes="c110_out_0" intLanes="" shape="700.00,1096.80 700.00,1100.00"/>
    <junction id="c110J" type="traffic_light" x="500.00" y="1100.00" incLanes="c110_in_0" intLanes="" shape="500.00,1100.00 500.00,1096.80 500.00,1100.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c111A" type="dead_end" x="0.00" y="1110.00" incLanes="" intLanes="" shape="0.00,1110.00 0.00,1106.80"/>
    <junction id="c111B" type="dead_end" x="700.00" y="1110.00" incLanes="c111_out_0" intLanes="" shape="700.00,1106.80 700.00,1110.00"/>
    <junction id="c111J" type="traffic_light" x="500.00" y="1110.00" incLanes="c111_in_0" intLanes="" shape="500.00,1110.00 500.00,1106.80 500.00,1110.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c112A" type="dead_end" x="0.00" y="1120.00" incLanes="" intLanes="" shape="0.00,1120.00 0.00,1116.80"/>
    <junction id="c112B" type="dead_end" x="700.00" y="1120.00" incLanes="c112_out_0" intLanes="" shape="700.00,1116.80 700.00,1120.00"/>
    <junction id="c112J" type="traffic_light" x="500.00" y="1120.00" incLanes="c112_in_0" intLanes="" shape="500.00,1120.00 500.00,1116.80 500.00,1120.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c113A" type="dead_end" x="0.00" y="1130.00" incLanes="" intLanes="" shape="0.00,1130.00 0.00,1126.80"/>
    <junction id="c113B" type="dead_end" x="700.00" y="1130.00" incLanes="c113_out_0" intLanes="" shape="700.00,1126.80 700.00,1130.00"/>
    <junction id="c113J" type="traffic_light" x="500.00" y="1130.00" incLanes="c113_in_0" intLanes="" shape="500.00,1130.00 500.00,1126.80 500.00,1130.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c114A" type="dead_end" x="0.00" y="1140.00" incLanes="" intLanes="" shape="0.00,1140.00 0.00,1136.80"/>
    <junction id="c114B" type="dead_end" x="700.00" y="1140.00" incLanes="c114_out_0" intLanes="" shape="700.00,1136.80 700.00,1140.00"/>
    <junction id="c114J" type="traffic_light" x="500.00" y="1140.00" incLanes="c114_in_0" intLanes="" shape="500.00,1140.00 500.00,1136.80 500.00,1140.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c115A" type="dead_end" x="0.00" y="1150.00" incLanes="" intLanes="" shape="0.00,1150.00 0.00,1146.80"/>
    <junction id="c115B" type="dead_end" x="700.00" y="1150.00" incLanes="c115_out_0" intLanes="" shape="700.00,1146.80 700.00,1150.00"/>
    <junction id="c115J" type="traffic_light" x="500.00" y="1150.00" incLanes="c115_in_0" intLanes="" shape="500.00,1150.00 500.00,1146.80 500.00,1150.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c116A" type="dead_end" x="0.00" y="1160.00" incLanes="" intLanes="" shape="0.00,1160.00 0.00,1156.80"/>
    <junction id="c116B" type="dead_end" x="700.00" y="1160.00" incLanes="c116_out_0" intLanes="" shape="700.00,1156.80 700.00,1160.00"/>
    <junction id="c116J" type="traffic_light" x="500.00" y="1160.00" incLanes="c116_in_0" intLanes="" shape="500.00,1160.00 500.00,1156.80 500.00,1160.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c117A" type="dead_end" x="0.00" y="1170.00" incLanes="" intLanes="" shape="0.00,1170.00 0.00,1166.80"/>
    <junction id="c117B" type="dead_end" x="700.00" y="1170.00" incLanes="c117_out_0" intLanes="" shape="700.00,1166.80 700.00,1170.00"/>
    <junction id="c117J" type="traffic_light" x="500.00" y="1170.00" incLanes="c117_in_0" intLanes="" shape="500.00,1170.00 500.00,1166.80 500.00,1170.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c118A" type="dead_end" x="0.00" y="1180.00" incLanes="" intLanes="" shape="0.00,1180.00 0.00,1176.80"/>
    <junction id="c118B" type="dead_end" x="700.00" y="1180.00" incLanes="c118_out_0" intLanes="" shape="700.00,1176.80 700.00,1180.00"/>
    <junction id="c118J" type="traffic_light" x="500.00" y="1180.00" incLanes="c118_in_0" intLanes="" shape="500.00,1180.00 500.00,1176.80 500.00,1180.00">
        <request index="0" response="0" foes="0"/>
    </junction>
    <junction id="c119A" type="dead_end" x="0.00" y="1190.00" incLanes="" intLanes="" shape="0.00,1190.00 0.00,1186.80"/>
    <junction id="c119B" type="dead_end" x="700.00" y="1190.00" incLanes="c119_out_0" intLanes="" shape="700.00,1186.80 700.00,1190.00"/>
    <junction id="c119J" type="traffic_light" x="500.00" y="1190.00" incLanes="c119_in_0" intLanes="" shape="500.00,1190.00 500.00,1186.80 500.00,1190.00">
        <request index="0" response="0" foes="0"/>
    </junction>

    <connection from="c000_in" to="c000_out" fromLane="0" toLane="0" tl="c000J" linkIndex="0" dir="s" state="O"/>
    <connection from="c001_in" to="c001_out" fromLane="0" toLane="0" tl="c001J" linkIndex="0" dir="s" state="O"/>
    <connection from="c002_in" to="c002_out" fromLane="0" toLane="0" tl="c002J" linkIndex="0" dir="s" state="O"/>
    <connection from="c003_in" to="c003_out" fromLane="0" toLane="0" tl="c003J" linkIndex="0" dir="s" state="O"/>
    <connection from="c004_in" to="c004_out" fromLane="0" toLane="0" tl="c004J" linkIndex="0" dir="s" state="O"/>
    <connection from="c005_in" to="c005_out" fromLane="0" toLane="0" tl="c005J" linkIndex="0" dir="s" state="O"/>
    <connection from="c006_in" to="c006_out" fromLane="0" toLane="0" tl="c006J" linkIndex="0" dir="s" state="O"/>
    <connection from="c007_in" to="c007_out" fromLane="0" toLane="0" tl="c007J" linkIndex="0" dir="s" state="O"/>
    <connection from="c008_in" to="c008_out" fromLane="0" toLane="0" tl="c008J" linkIndex="0" dir="s" state="O"/>
    <connection from="c009_in" to="c009_out" fromLane="0" toLane="0" tl="c009J" linkIndex="0" dir="s" state="O"/>
    <connection from="c010_in" to="c010_out" fromLane="0" toLane="0" tl="c010J" linkIndex="0" dir="s" state="O"/>
    <connection from="c011_in" to="c011_out" fromLane="0" toLane="0" tl="c011J" linkIndex="0" dir="s" state="O"/>
    <connection from="c012_in" to="c012_out" fromLane="0" toLane="0" tl="c012J" linkIndex="0" dir="s" state="O"/>
    <connection from="c013_in" to="c013_out" fromLane="0" toLane="0" tl="c013J" linkIndex="0" dir="s" state="O"/>
    <connection from="c014_in" to="c014_out" fromLane="0" toLane="0" tl="c014J" linkIndex="0" dir="s" state="O"/>
    <connection from="c015_in" to="c015_out" fromLane="0" toLane="0" tl="c015J" linkIndex="0" dir="s" state="O"/>
    <connection from="c016_in" to="c016_out" fromLane="0" toLane="0" tl="c016J" linkIndex="0" dir="s" state="O"/>
    <connection from="c017_in" to="c017_out" fromLane="0" toLane="0" tl="c017J" linkIndex="0" dir="s" state="O"/>
    <connection from="c018_in" to="c018_out" fromLane="0" toLane="0" tl="c018J" linkIndex="0" dir="s" state="O"/>
    <connection from="c019_in" to="c019_out" fromLane="0" toLane="0" tl="c019J" linkIndex="0" dir="s" state="O"/>
    <connection from="c020_in" to="c020_out" fromLane="0" toLane="0" tl="c020J" linkIndex="0" dir="s" state="O"/>
    <connection from="c021_in" to="c021_out" fromLane="0" toLane="0" tl="c021J" linkIndex="0" dir="s" state="O"/>
    <connection from="c022_in" to="c022_out" fromLane="0" toLane="0" tl="c022J" linkIndex="0" dir="s" state="O"/>
    <connection from="c023_in" to="c023_out" fromLane="0" toLane="0" tl="c023J" linkIndex="0" dir="s" state="O"/>
    <connection from="c024_in" to="c024_out" fromLane="0" toLane="0" tl="c024J" linkIndex="0" dir="s" state="O"/>
    <connection from="c025_in" to="c025_out" fromLane="0" toLane="0" tl="c025J" linkIndex="0" dir="s" state="O"/>
    <connection from="c026_in" to="c026_out" fromLane="0" toLane="0" tl="c026J" linkIndex="0" dir="s" state="O"/>
    <connection from="c027_in" to="c027_out" fromLane="0" toLane="0" tl="c027J" linkIndex="0" dir="s" state="O"/>
    <connection from="c028_in" to="c028_out" fromLane="0" toLane="0" tl="c028J" linkIndex="0" dir="s" state="O"/>
    <connection from="c029_in" to="c029_out" fromLane="0" toLane="0" tl="c029J" linkIndex="0" dir="s" state="O"/>
    <connection from="c030_in" to="c030_out" fromLane="0" toLane="0" tl="c030J" linkIndex="0" dir="s" state="O"/>
    <connection from="c031_in" to="c031_out" fromLane="0" toLane="0" tl="c031J" linkIndex="0" dir="s" state="O"/>
    <connection from="c032_in" to="c032_out" fromLane="0" toLane="0" tl="c032J" linkIndex="0" dir="s" state="O"/>
    <connection from="c033_in" to="c033_out" fromLane="0" toLane="0" tl="c033J" linkIndex="0" dir="s" state="O"/>
    <connection from="c034_in" to="c034_out" fromLane="0" toLane="0" tl="c034J" linkIndex="0" dir="s" state="O"/>
    <connection from="c035_in" to="c035_out" fromLane="0" toLane="0" tl="c035J" linkIndex="0" dir="s" state="O"/>
    <connection from="c036_in" to="c036_out" fromLane="0" toLane="0" tl="c036J" linkIndex="0" dir="s" state="O"/>
    <connection from="c037_in" to="c037_out" fromLane="0" toLane="0" tl="c037J" linkIndex="0" dir="s" state="O"/>
    <connection from="c038_in" to="c038_out" fromLane="0" toLane="0" tl="c038J" linkIndex="0" dir="s" state="O"/>
    <connection from="c039_in" to="c039_out" fromLane="0" toLane="0" tl="c039J" linkIndex="0" dir="s" state="O"/>
    <connection from="c040_in" to="c040_out" fromLane="0" toLane="0" tl="c040J" linkIndex="0" dir="s" state="O"/>
    <connection from="c041_in" to="c041_out" fromLane="0" toLane="0" tl="c041J" linkIndex="0" dir="s" state="O"/>
    <connection from="c042_in" to="c042_out" fromLane="0" toLane="0" tl="c042J" linkIndex="0" dir="s" state="O"/>
    <connection from="c043_in" to="c043_out" fromLane="0" toLane="0" tl="c043J" linkIndex="0" dir="s" state="O"/>
    <connection from="c044_in" to="c044_out" fromLane="0" toLane="0" tl="c044J" linkIndex="0" dir="s" state="O"/>
    <connection from="c045_in" to="c045_out" fromLane="0" toLane="0" tl="c045J" linkIndex="0" dir="s" state="O"/>
    <connection from="c046_in" to="c046_out" fromLane="0" toLane="0" tl="c046J" linkIndex="0" dir="s" state="O"/>
    <connection from="c047_in" to="c047_out" fromLane="0" toLane="0" tl="c047J" linkIndex="0" dir="s" state="O"/>
    <connection from="c048_in" to="c048_out" fromLane="0" toLane="0" tl="c048J" linkIndex="0" dir="s" state="O"/>
    <connection from="c049_in" to="c049_out" fromLane="0" toLane="0" tl="c049J" linkIndex="0" dir="s" state="O"/>
    <connection from="c050_in" to="c050_out" fromLane="0" toLane="0" tl="c050J" linkIndex="0" dir="s" state="O"/>
    <connection from="c051_in" to="c051_out" fromLane="0" toLane="0" tl="c051J" linkIndex="0" dir="s" state="O"/>
    <connection from="c052_in" to="c052_out" fromLane="0" toLane="0" tl="c052J" linkIndex="0" dir="s" state="O"/>
    <connection from="c053_in" to="c053_out" fromLane="0" toLane="0" tl="c053J" linkIndex="0" dir="s" state="O"/>
    <connection from="c054_in" to="c054_out" fromLane="0" toLane="0" tl="c054J" linkIndex="0" dir="s" state="O"/>
    <connection from="c055_in" to="c055_out" fromLane="0" toLane="0" tl="c055J" linkIndex="0" dir="s" state="O"/>
    <connection from="c056_in" to="c056_out" fromLane="0" toLane="0" tl="c056J" linkIndex="0" dir="s" state="O"/>
    <connection from="c057_in" to="c057_out" fromLane="0" toLane="0" tl="c057J" linkIndex="0" dir="s" state="O"/>
    <connection from="c058_in" to="c058_out" fromLane="0" toLane="0" tl="c058J" linkIndex="0" dir="s" state="O"/>
    <connection from="c059_in" to="c059_out" fromLane="0" toLane="0" tl="c059J" linkIndex="0" dir="s" state="O"/>
    <connection from="c060_in" to="c060_out" fromLane="0" toLane="0" tl="c060J" linkIndex="0" dir="s" state="O"/>
    <connection from="c061_in" to="c061_out" fromLane="0" toLane="0" tl="c061J" linkIndex="0" dir="s" state="O"/>
    <connection from="c062_in" to="c062_out" fromLane="0" toLane="0" tl="c062J" linkIndex="0" dir="s" state="O"/>
    <connection from="c063_in" to="c063_out" fromLane="0" toLane="0" tl="c063J" linkIndex="0" dir="s" state="O"/>
    <connection from="c064_in" to="c064_out" fromLane="0" toLane="0" tl="c064J" linkIndex="0" dir="s" state="O"/>
    <connection from="c065_in" to="c065_out" fromLane="0" toLane="0" tl="c065J" linkIndex="0" dir="s" state="O"/>
    <connection from="c066_in" to="c066_out" fromLane="0" toLane="0" tl="c066J" linkIndex="0" dir="s" state="O"/>
    <connection from="c067_in" to="c067_out" fromLane="0" toLane="0" tl="c067J" linkIndex="0" dir="s" state="O"/>
    <connection from="c068_in" to="c068_out" fromLane="0" toLane="0" tl="c068J" linkIndex="0" dir="s" state="O"/>
    <connection from="c069_in" to="c069_out" fromLane="0" toLane="0" tl="c069J" linkIndex="0" dir="s" state="O"/>
    <connection from="c070_in" to="c070_out" fromLane="0" toLane="0" tl="c070J" linkIndex="0" dir="s" state="O"/>
    <connection from="c071_in" to="c071_out" fromLane="0" toLane="0" tl="c071J" linkIndex="0" dir="s" state="O"/>
    <connection from="c072_in" to="c072_out" fromLane="0" toLane="0" tl="c072J" linkIndex="0" dir="s" state="O"/>
    <connection from="c073_in" to="c073_out" fromLane="0" toLane="0" tl="c073J" linkIndex="0" dir="s" state="O"/>
    <connection from="c074_in" to="c074_out" fromLane="0" toLane="0" tl="c074J" linkIndex="0" dir="s" state="O"/>
    <connection from="c075_in" to="c075_out" fromLane="0" toLane="0" tl="c075J" linkIndex="0" dir="s" state="O"/>
    <connection from="c076_in" to="c076_out" fromLane="0" toLane="0" tl="c076J" linkIndex="0" dir="s" state="O"/>
    <connection from="c077_in" to="c077_out" fromLane="0" toLane="0" tl="c077J" linkIndex="0" dir="s" state="O"/>
    <connection from="c078_in" to="c078_out" fromLane="0" toLane="0" tl="c078J" linkIndex="0" dir="s" state="O"/>
    <connection from="c079_in" to="c079_out" fromLane="0" toLane="0" tl="c079J" linkIndex="0" dir="s" state="O"/>
    <connection from="c080_in" to="c080_out" fromLane="0" toLane="0" tl="c080J" linkIndex="0" dir="s" state="O"/>
    <connection from="c081_in" to="c081_out" fromLane="0" toLane="0" tl="c081J" linkIndex="0" dir="s" state="O"/>
    <connection from="c082_in" to="c082_out" fromLane="0" toLane="0" tl="c082J" linkIndex="0" dir="s" state="O"/>
    <connection from="c083_in" to="c083_out" fromLane="0" toLane="0" tl="c083J" linkIndex="0" dir="s" state="O"/>
    <connection from="c084_in" to="c084_out" fromLane="0" toLane="0" tl="c084J" linkIndex="0" dir="s" state="O"/>
    <connection from="c085_in" to="c085_out" fromLane="0" toLane="0" tl="c085J" linkIndex="0" dir="s" state="O"/>
    <connection from="c086_in" to="c086_out" fromLane="0" toLane="0" tl="c086J" linkIndex="0" dir="s" state="O"/>
    <connection from="c087_in" to="c087_out" fromLane="0" toLane="0" tl="c087J" linkIndex="0" dir="s" state="O"/>
    <connection from="c088_in" to="c088_out" fromLane="0" toLane="0" tl="c088J" linkIndex="0" dir="s" state="O"/>
    <connection from="c089_in" to="c089_out" fromLane="0" toLane="0" tl="c089J" linkIndex="0" dir="s" state="O"/>
    <connection from="c090_in" to="c090_out" fromLane="0" toLane="0" tl="c090J" linkIndex="0" dir="s" state="O"/>
    <connection from="c091_in" to="c091_out" fromLane="0" toLane="0" tl="c091J" linkIndex="0" dir="s" state="O"/>
    <connection from="c092_in" to="c092_out" fromLane="0" toLane="0" tl="c092J" linkIndex="0" dir="s" state="O"/>
    <connection from="c093_in" to="c093_out" fromLane="0" toLane="0" tl="c093J" linkIndex="0" dir="s" state="O"/>
    <connection from="c094_in" to="c094_out" fromLane="0" toLane="0" tl="c094J" linkIndex="0" dir="s" state="O"/>
    <connection from="c095_in" to="c095_out" fromLane="0" toLane="0" tl="c095J" linkIndex="0" dir="s" state="O"/>
    <connection from="c096_in" to="c096_out" fromLane="0" toLane="0" tl="c096J" linkIndex="0" dir="s" state="O"/>
    <connection from="c097_in" to="c097_out" fromLane="0" toLane="0" tl="c097J" linkIndex="0" dir="s" state="O"/>
    <connection from="c098_in" to="c098_out" fromLane="0" toLane="0" tl="c098J" linkIndex="0" dir="s" state="O"/>
    <connection from="c099_in" to="c099_out" fromLane="0" toLane="0" tl="c099J" linkIndex="0" dir="s" state="O"/>
    <connection from="c100_in" to="c100_out" fromLane="0" toLane="0" tl="c100J" linkIndex="0" dir="s" state="O"/>
    <connection from="c101_in" to="c101_out" fromLane="0" toLane="0" tl="c101J" linkIndex="0" dir="s" state="O"/>
    <connection from="c102_in" to="c102_out" fromLane="0" toLane="0" tl="c102J" linkIndex="0" dir="s" state="O"/>
    <connection from="c103_in" to="c103_out" fromLane="0" toLane="0" tl="c103J" linkIndex="0" dir="s" state="O"/>
    <connection from="c104_in" to="c104_out" fromLane="0" toLane="0" tl="c104J" linkIndex="0" dir="s" state="O"/>
    <connection from="c105_in" to="c105_out" fromLane="0" toLane="0" tl="c105J" linkIndex="0" dir="s" state="O"/>
    <connection from="c106_in" to="c106_out" fromLane="0" toLane="0" tl="c106J" linkIndex="0" dir="s" state="O"/>
    <connection from="c107_in" to="c107_out" fromLane="0" toLane="0" tl="c107J" linkIndex="0" dir="s" state="O"/>
    <connection from="c108_in" to="c108_out" fromLane="0" toLane="0" tl="c108J" linkIndex="0" dir="s" state="O"/>
    <connection from="c109_in" to="c109_out" fromLane="0" toLane="0" tl="c109J" linkIndex="0" dir="s" state="O"/>
    <connection from="c110_in" to="c110_out" fromLane="0" toLane="0" tl="c110J" linkIndex="0" dir="s" state="O"/>
    <connection from="c111_in" to="c111_out" fromLane="0" toLane="0" tl="c111J" linkIndex="0" dir="s" state="O"/>
    <connection from="c112_in" to="c112_out" fromLane="0" toLane="0" tl="c112J" linkIndex="0" dir="s" state="O"/>
    <connection from="c113_in" to="c113_out" fromLane="0" toLane="0" tl="c113J" linkIndex="0" dir="s" state="O"/>
    <connection from="c114_in" to="c114_out" fromLane="0" toLane="0" tl="c114J" linkIndex="0" dir="s" state="O"/>
    <connection from="c115_in" to="c115_out" fromLane="0" toLane="0" tl="c115J" linkIndex="0" dir="s" state="O"/>
    <connection from="c116_in" to="c116_out" fromLane="0" toLane="0" tl="c116J" linkIndex="0" dir="s" state="O"/>
    <connection from="c117_in" to="c117_out" fromLane="0" toLane="0" tl="c117J" linkIndex="0" dir="s" state="O"/>
    <connection from="c118_in" to="c118_out" fromLane="0" toLane="0" tl="c118J" linkIndex="0" dir="s" state="O"/>
    <connection from="c119_in" to="c119_out" fromLane="0" toLane="0" tl="c119J" linkIndex="0" dir="s" state="O"/>

</net>
