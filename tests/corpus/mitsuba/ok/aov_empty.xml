<?xml version="1.0"?>
<!-- An aov integrator with no AOV and no nested integrator: Mitsuba 3.9.1 warns and renders
     a black film. -->
<scene version="3.0.0">
    <integrator type="aov">
        <string name="aovs" value=""/>
    </integrator>
    <shape type="sphere"/>
</scene>
