<scene version="3.0.0">
    <sensor type="perspective" id="cam">
        <float name="fov" value="45"/>
        <film type="hdrfilm">
            <string name="pixel_format" value="luminance_alpha"/>
            <string name="file_format" value="openexr"/>
            <rfilter type="gaussian">
                <float name="stddev" value="1"/>
            </rfilter>
        </film>
    </sensor>
    <!-- Only the first sensor is rendered, as in Mitsuba. -->
    <sensor type="perspective">
        <film type="hdrfilm">
            <string name="pixel_format" value="luminance"/>
            <rfilter type="tent">
                <float name="radius" value="2"/>
            </rfilter>
        </film>
    </sensor>
</scene>
