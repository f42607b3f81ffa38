<routes>
    <!-- departPos 355 to 384.75 m: crossings spread over steps 9 to 11 -->
    <vType id="car" speedDev="0"/>
    <route id="r000" edges="c000_in c000_out"/>
    <route id="r001" edges="c001_in c001_out"/>
    <route id="r002" edges="c002_in c002_out"/>
    <route id="r003" edges="c003_in c003_out"/>
    <route id="r004" edges="c004_in c004_out"/>
    <route id="r005" edges="c005_in c005_out"/>
    <route id="r006" edges="c006_in c006_out"/>
    <route id="r007" edges="c007_in c007_out"/>
    <route id="r008" edges="c008_in c008_out"/>
    <route id="r009" edges="c009_in c009_out"/>
    <route id="r010" edges="c010_in c010_out"/>
    <route id="r011" edges="c011_in c011_out"/>
    <route id="r012" edges="c012_in c012_out"/>
    <route id="r013" edges="c013_in c013_out"/>
    <route id="r014" edges="c014_in c014_out"/>
    <route id="r015" edges="c015_in c015_out"/>
    <route id="r016" edges="c016_in c016_out"/>
    <route id="r017" edges="c017_in c017_out"/>
    <route id="r018" edges="c018_in c018_out"/>
    <route id="r019" edges="c019_in c019_out"/>
    <route id="r020" edges="c020_in c020_out"/>
    <route id="r021" edges="c021_in c021_out"/>
    <route id="r022" edges="c022_in c022_out"/>
    <route id="r023" edges="c023_in c023_out"/>
    <route id="r024" edges="c024_in c024_out"/>
    <route id="r025" edges="c025_in c025_out"/>
    <route id="r026" edges="c026_in c026_out"/>
    <route id="r027" edges="c027_in c027_out"/>
    <route id="r028" edges="c028_in c028_out"/>
    <route id="r029" edges="c029_in c029_out"/>
    <route id="r030" edges="c030_in c030_out"/>
    <route id="r031" edges="c031_in c031_out"/>
    <route id="r032" edges="c032_in c032_out"/>
    <route id="r033" edges="c033_in c033_out"/>
    <route id="r034" edges="c034_in c034_out"/>
    <route id="r035" edges="c035_in c035_out"/>
    <route id="r036" edges="c036_in c036_out"/>
    <route id="r037" edges="c037_in c037_out"/>
    <route id="r038" edges="c038_in c038_out"/>
    <route id="r039" edges="c039_in c039_out"/>
    <route id="r040" edges="c040_in c040_out"/>
    <route id="r041" edges="c041_in c041_out"/>
    <route id="r042" edges="c042_in c042_out"/>
    <route id="r043" edges="c043_in c043_out"/>
    <route id="r044" edges="c044_in c044_out"/>
    <route id="r045" edges="c045_in c045_out"/>
    <route id="r046" edges="c046_in c046_out"/>
    <route id="r047" edges="c047_in c047_out"/>
    <route id="r048" edges="c048_in c048_out"/>
    <route id="r049" edges="c049_in c049_out"/>
    <route id="r050" edges="c050_in c050_out"/>
    <route id="r051" edges="c051_in c051_out"/>
    <route id="r052" edges="c052_in c052_out"/>
    <route id="r053" edges="c053_in c053_out"/>
    <route id="r054" edges="c054_in c054_out"/>
    <route id="r055" edges="c055_in c055_out"/>
    <route id="r056" edges="c056_in c056_out"/>
    <route id="r057" edges="c057_in c057_out"/>
    <route id="r058" edges="c058_in c058_out"/>
    <route id="r059" edges="c059_in c059_out"/>
    <route id="r060" edges="c060_in c060_out"/>
    <route id="r061" edges="c061_in c061_out"/>
    <route id="r062" edges="c062_in c062_out"/>
    <route id="r063" edges="c063_in c063_out"/>
    <route id="r064" edges="c064_in c064_out"/>
    <route id="r065" edges="c065_in c065_out"/>
    <route id="r066" edges="c066_in c066_out"/>
    <route id="r067" edges="c067_in c067_out"/>
    <route id="r068" edges="c068_in c068_out"/>
    <route id="r069" edges="c069_in c069_out"/>
    <route id="r070" edges="c070_in c070_out"/>
    <route id="r071" edges="c071_in c071_out"/>
    <route id="r072" edges="c072_in c072_out"/>
    <route id="r073" edges="c073_in c073_out"/>
    <route id="r074" edges="c074_in c074_out"/>
    <route id="r075" edges="c075_in c075_out"/>
    <route id="r076" edges="c076_in c076_out"/>
    <route id="r077" edges="c077_in c077_out"/>
    <route id="r078" edges="c078_in c078_out"/>
    <route id="r079" edges="c079_in c079_out"/>
    <route id="r080" edges="c080_in c080_out"/>
    <route id="r081" edges="c081_in c081_out"/>
    <route id="r082" edges="c082_in c082_out"/>
    <route id="r083" edges="c083_in c083_out"/>
    <route id="r084" edges="c084_in c084_out"/>
    <route id="r085" edges="c085_in c085_out"/>
    <route id="r086" edges="c086_in c086_out"/>
    <route id="r087" edges="c087_in c087_out"/>
    <route id="r088" edges="c088_in c088_out"/>
    <route id="r089" edges="c089_in c089_out"/>
    <route id="r090" edges="c090_in c090_out"/>
    <route id="r091" edges="c091_in c091_out"/>
    <route id="r092" edges="c092_in c092_out"/>
    <route id="r093" edges="c093_in c093_out"/>
    <route id="r094" edges="c094_in c094_out"/>
    <route id="r095" edges="c095_in c095_out"/>
    <route id="r096" edges="c096_in c096_out"/>
    <route id="r097" edges="c097_in c097_out"/>
    <route id="r098" edges="c098_in c098_out"/>
    <route id="r099" edges="c099_in c099_out"/>
    <route id="r100" edges="c100_in c100_out"/>
    <route id="r101" edges="c101_in c101_out"/>
    <route id="r102" edges="c102_in c102_out"/>
    <route id="r103" edges="c103_in c103_out"/>
    <route id="r104" edges="c104_in c104_out"/>
    <route id="r105" edges="c105_in c105_out"/>
    <route id="r106" edges="c106_in c106_out"/>
    <route id="r107" edges="c107_in c107_out"/>
    <route id="r108" edges="c108_in c108_out"/>
    <route id="r109" edges="c109_in c109_out"/>
    <route id="r110" edges="c110_in c110_out"/>
    <route id="r111" edges="c111_in c111_out"/>
    <route id="r112" edges="c112_in c112_out"/>
    <route id="r113" edges="c113_in c113_out"/>
    <route id="r114" edges="c114_in c114_out"/>
    <route id="r115" edges="c115_in c115_out"/>
    <route id="r116" edges="c116_in c116_out"/>
    <route id="r117" edges="c117_in c117_out"/>
    <route id="r118" edges="c118_in c118_out"/>
    <route id="r119" edges="c119_in c119_out"/>
    <vehicle id="v000" type="car" route="r000" depart="0" departPos="355.00" departSpeed="13.89"/>
    <vehicle id="v001" type="car" route="r001" depart="0" departPos="355.25" departSpeed="13.89"/>
    <vehicle id="v002" type="car" route="r002" depart="0" departPos="355.50" departSpeed="13.89"/>
    <vehicle id="v003" type="car" route="r003" depart="0" departPos="355.75" departSpeed="13.89"/>
    <vehicle id="v004" type="car" route="r004" depart="0" departPos="356.00" departSpeed="13.89"/>
    <vehicle id="v005" type="car" route="r005" depart="0" departPos="356.25" departSpeed="13.89"/>
    <vehicle id="v006" type="car" route="r006" depart="0" departPos="356.50" departSpeed="13.89"/>
    <vehicle id="v007" type="car" route="r007" depart="0" departPos="356.75" departSpeed="13.89"/>
    <vehicle id="v008" type="car" route="r008" depart="0" departPos="357.00" departSpeed="13.89"/>
    <vehicle id="v009" type="car" route="r009" depart="0" departPos="357.25" departSpeed="13.89"/>
    <vehicle id="v010" type="car" route="r010" depart="0" departPos="357.50" departSpeed="13.89"/>
    <vehicle id="v011" type="car" route="r011" depart="0" departPos="357.75" departSpeed="13.89"/>
    <vehicle id="v012" type="car" route="r012" depart="0" departPos="358.00" departSpeed="13.89"/>
    <vehicle id="v013" type="car" route="r013" depart="0" departPos="358.25" departSpeed="13.89"/>
    <vehicle id="v014" type="car" route="r014" depart="0" departPos="358.50" departSpeed="13.89"/>
    <vehicle id="v015" type="car" route="r015" depart="0" departPos="358.75" departSpeed="13.89"/>
    <vehicle id="v016" type="car" route="r016" depart="0" departPos="359.00" departSpeed="13.89"/>
    <vehicle id="v017" type="car" route="r017" depart="0" departPos="359.25" departSpeed="13.89"/>
    <vehicle id="v018" type="car" route="r018" depart="0" departPos="359.50" departSpeed="13.89"/>
    <vehicle id="v019" type="car" route="r019" depart="0" departPos="359.75" departSpeed="13.89"/>
    <vehicle id="v020" type="car" route="r020" depart="0" departPos="360.00" departSpeed="13.89"/>
    <vehicle id="v021" type="car" route="r021" depart="0" departPos="360.25" departSpeed="13.89"/>
    <vehicle id="v022" type="car" route="r022" depart="0" departPos="360.50" departSpeed="13.89"/>
    <vehicle id="v023" type="car" route="r023" depart="0" departPos="360.75" departSpeed="13.89"/>
    <vehicle id="v024" type="car" route="r024" depart="0" departPos="361.00" departSpeed="13.89"/>
    <vehicle id="v025" type="car" route="r025" depart="0" departPos="361.25" departSpeed="13.89"/>
    <vehicle id="v026" type="car" route="r026" depart="0" departPos="361.50" departSpeed="13.89"/>
    <vehicle id="v027" type="car" route="r027" depart="0" departPos="361.75" departSpeed="13.89"/>
    <vehicle id="v028" type="car" route="r028" depart="0" departPos="362.00" departSpeed="13.89"/>
    <vehicle id="v029" type="car" route="r029" depart="0" departPos="362.25" departSpeed="13.89"/>
    <vehicle id="v030" type="car" route="r030" depart="0" departPos="362.50" departSpeed="13.89"/>
    <vehicle id="v031" type="car" route="r031" depart="0" departPos="362.75" departSpeed="13.89"/>
    <vehicle id="v032" type="car" route="r032" depart="0" departPos="363.00" departSpeed="13.89"/>
    <vehicle id="v033" type="car" route="r033" depart="0" departPos="363.25" departSpeed="13.89"/>
    <vehicle id="v034" type="car" route="r034" depart="0" departPos="363.50" departSpeed="13.89"/>
    <vehicle id="v035" type="car" route="r035" depart="0" departPos="363.75" departSpeed="13.89"/>
    <vehicle id="v036" type="car" route="r036" depart="0" departPos="364.00" departSpeed="13.89"/>
    <vehicle id="v037" type="car" route="r037" depart="0" departPos="364.25" departSpeed="13.89"/>
    <vehicle id="v038" type="car" route="r038" depart="0" departPos="364.50" departSpeed="13.89"/>
    <vehicle id="v039" type="car" route="r039" depart="0" departPos="364.75" departSpeed="13.89"/>
    <vehicle id="v040" type="car" route="r040" depart="0" departPos="365.00" departSpeed="13.89"/>
    <vehicle id="v041" type="car" route="r041" depart="0" departPos="365.25" departSpeed="13.89"/>
    <vehicle id="v042" type="car" route="r042" depart="0" departPos="365.50" departSpeed="13.89"/>
    <vehicle id="v043" type="car" route="r043" depart="0" departPos="365.75" departSpeed="13.89"/>
    <vehicle id="v044" type="car" route="r044" depart="0" departPos="366.00" departSpeed="13.89"/>
    <vehicle id="v045" type="car" route="r045" depart="0" departPos="366.25" departSpeed="13.89"/>
    <vehicle id="v046" type="car" route="r046" depart="0" departPos="366.50" departSpeed="13.89"/>
    <vehicle id="v047" type="car" route="r047" depart="0" departPos="366.75" departSpeed="13.89"/>
    <vehicle id="v048" type="car" route="r048" depart="0" departPos="367.00" departSpeed="13.89"/>
    <vehicle id="v049" type="car" route="r049" depart="0" departPos="367.25" departSpeed="13.89"/>
    <vehicle id="v050" type="car" route="r050" depart="0" departPos="367.50" departSpeed="13.89"/>
    <vehicle id="v051" type="car" route="r051" depart="0" departPos="367.75" departSpeed="13.89"/>
    <vehicle id="v052" type="car" route="r052" depart="0" departPos="368.00" departSpeed="13.89"/>
    <vehicle id="v053" type="car" route="r053" depart="0" departPos="368.25" departSpeed="13.89"/>
    <vehicle id="v054" type="car" route="r054" depart="0" departPos="368.50" departSpeed="13.89"/>
    <vehicle id="v055" type="car" route="r055" depart="0" departPos="368.75" departSpeed="13.89"/>
    <vehicle id="v056" type="car" route="r056" depart="0" departPos="369.00" departSpeed="13.89"/>
    <vehicle id="v057" type="car" route="r057" depart="0" departPos="369.25" departSpeed="13.89"/>
    <vehicle id="v058" type="car" route="r058" depart="0" departPos="369.50" departSpeed="13.89"/>
    <vehicle id="v059" type="car" route="r059" depart="0" departPos="369.75" departSpeed="13.89"/>
    <vehicle id="v060" type="car" route="r060" depart="0" departPos="370.00" departSpeed="13.89"/>
    <vehicle id="v061" type="car" route="r061" depart="0" departPos="370.25" departSpeed="13.89"/>
    <vehicle id="v062" type="car" route="r062" depart="0" departPos="370.50" departSpeed="13.89"/>
    <vehicle id="v063" type="car" route="r063" depart="0" departPos="370.75" departSpeed="13.89"/>
    <vehicle id="v064" type="car" route="r064" depart="0" departPos="371.00" departSpeed="13.89"/>
    <vehicle id="v065" type="car" route="r065" depart="0" departPos="371.25" departSpeed="13.89"/>
    <vehicle id="v066" type="car" route="r066" depart="0" departPos="371.50" departSpeed="13.89"/>
    <vehicle id="v067" type="car" route="r067" depart="0" departPos="371.75" departSpeed="13.89"/>
    <vehicle id="v068" type="car" route="r068" depart="0" departPos="372.00" departSpeed="13.89"/>
    <vehicle id="v069" type="car" route="r069" depart="0" departPos="372.25" departSpeed="13.89"/>
    <vehicle id="v070" type="car" route="r070" depart="0" departPos="372.50" departSpeed="13.89"/>
    <vehicle id="v071" type="car" route="r071" depart="0" departPos="372.75" departSpeed="13.89"/>
    <vehicle id="v072" type="car" route="r072" depart="0" departPos="373.00" departSpeed="13.89"/>
    <vehicle id="v073" type="car" route="r073" depart="0" departPos="373.25" departSpeed="13.89"/>
    <vehicle id="v074" type="car" route="r074" depart="0" departPos="373.50" departSpeed="13.89"/>
    <vehicle id="v075" type="car" route="r075" depart="0" departPos="373.75" departSpeed="13.89"/>
    <vehicle id="v076" type="car" route="r076" depart="0" departPos="374.00" departSpeed="13.89"/>
    <vehicle id="v077" type="car" route="r077" depart="0" departPos="374.25" departSpeed="13.89"/>
    <vehicle id="v078" type="car" route="r078" depart="0" departPos="374.50" departSpeed="13.89"/>
    <vehicle id="v079" type="car" route="r079" depart="0" departPos="374.75" departSpeed="13.89"/>
    <vehicle id="v080" type="car" route="r080" depart="0" departPos="375.00" departSpeed="13.89"/>
    <vehicle id="v081" type="car" route="r081" depart="0" departPos="375.25" departSpeed="13.89"/>
    <vehicle id="v082" type="car" route="r082" depart="0" departPos="375.50" departSpeed="13.89"/>
    <vehicle id="v083" type="car" route="r083" depart="0" departPos="375.75" departSpeed="13.89"/>
    <vehicle id="v084" type="car" route="r084" depart="0" departPos="376.00" departSpeed="13.89"/>
    <vehicle id="v085" type="car" route="r085" depart="0" departPos="376.25" departSpeed="13.89"/>
    <vehicle id="v086" type="car" route="r086" depart="0" departPos="376.50" departSpeed="13.89"/>
    <vehicle id="v087" type="car" route="r087" depart="0" departPos="376.75" departSpeed="13.89"/>
    <vehicle id="v088" type="car" route="r088" depart="0" departPos="377.00" departSpeed="13.89"/>
    <vehicle id="v089" type="car" route="r089" depart="0" departPos="377.25" departSpeed="13.89"/>
    <vehicle id="v090" type="car" route="r090" depart="0" departPos="377.50" departSpeed="13.89"/>
    <vehicle id="v091" type="car" route="r091" depart="0" departPos="377.75" departSpeed="13.89"/>
    <vehicle id="v092" type="car" route="r092" depart="0" departPos="378.00" departSpeed="13.89"/>
    <vehicle id="v093" type="car" route="r093" depart="0" departPos="378.25" departSpeed="13.89"/>
    <vehicle id="v094" type="car" route="r094" depart="0" departPos="378.50" departSpeed="13.89"/>
    <vehicle id="v095" type="car" route="r095" depart="0" departPos="378.75" departSpeed="13.89"/>
    <vehicle id="v096" type="car" route="r096" depart="0" departPos="379.00" departSpeed="13.89"/>
    <vehicle id="v097" type="car" route="r097" depart="0" departPos="379.25" departSpeed="13.89"/>
    <vehicle id="v098" type="car" route="r098" depart="0" departPos="379.50" departSpeed="13.89"/>
    <vehicle id="v099" type="car" route="r099" depart="0" departPos="379.75" departSpeed="13.89"/>
    <vehicle id="v100" type="car" route="r100" depart="0" departPos="380.00" departSpeed="13.89"/>
    <vehicle id="v101" type="car" route="r101" depart="0" departPos="380.25" departSpeed="13.89"/>
    <vehicle id="v102" type="car" route="r102" depart="0" departPos="380.50" departSpeed="13.89"/>
    <vehicle id="v103" type="car" route="r103" depart="0" departPos="380.75" departSpeed="13.89"/>
    <vehicle id="v104" type="car" route="r104" depart="0" departPos="381.00" departSpeed="13.89"/>
    <vehicle id="v105" type="car" route="r105" depart="0" departPos="381.25" departSpeed="13.89"/>
    <vehicle id="v106" type="car" route="r106" depart="0" departPos="381.50" departSpeed="13.89"/>
    <vehicle id="v107" type="car" route="r107" depart="0" departPos="381.75" departSpeed="13.89"/>
    <vehicle id="v108" type="car" route="r108" depart="0" departPos="382.00" departSpeed="13.89"/>
    <vehicle id="v109" type="car" route="r109" depart="0" departPos="382.25" departSpeed="13.89"/>
    <vehicle id="v110" type="car" route="r110" depart="0" departPos="382.50" departSpeed="13.89"/>
    <vehicle id="v111" type="car" route="r111" depart="0" departPos="382.75" departSpeed="13.89"/>
    <vehicle id="v112" type="car" route="r112" depart="0" departPos="383.00" departSpeed="13.89"/>
    <vehicle id="v113" type="car" route="r113" depart="0" departPos="383.25" departSpeed="13.89"/>
    <vehicle id="v114" type="car" route="r114" depart="0" departPos="383.50" departSpeed="13.89"/>
    <vehicle id="v115" type="car" route="r115" depart="0" departPos="383.75" departSpeed="13.89"/>
    <vehicle id="v116" type="car" route="r116" depart="0" departPos="384.00" departSpeed="13.89"/>
    <vehicle id="v117" type="car" route="r117" depart="0" departPos="384.25" departSpeed="13.89"/>
    <vehicle id="v118" type="car" route="r118" depart="0" departPos="384.50" departSpeed="13.89"/>
    <vehicle id="v119" type="car" route="r119" depart="0" departPos="384.75" departSpeed="13.89"/>
</routes>
