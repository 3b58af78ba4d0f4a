<scene version="3.0.0">
<default name="a0" value="xxxxxxxxxxxxxxxx"/>
<default name="a1" value="$a0$a0$a0$a0$a0$a0$a0$a0"/>
<default name="a2" value="$a1$a1$a1$a1$a1$a1$a1$a1"/>
<default name="a3" value="$a2$a2$a2$a2$a2$a2$a2$a2"/>
<default name="a4" value="$a3$a3$a3$a3$a3$a3$a3$a3"/>
<default name="a5" value="$a4$a4$a4$a4$a4$a4$a4$a4"/>
<default name="a6" value="$a5$a5$a5$a5$a5$a5$a5$a5"/>
<default name="a7" value="$a6$a6$a6$a6$a6$a6$a6$a6"/>
<default name="a8" value="$a7$a7$a7$a7$a7$a7$a7$a7"/>
<default name="a9" value="$a8$a8$a8$a8$a8$a8$a8$a8"/>
<default name="a10" value="$a9$a9$a9$a9$a9$a9$a9$a9"/>
<default name="a11" value="$a10$a10$a10$a10$a10$a10$a10$a10"/>
<float name="x" value="$a11"/>
</scene>
