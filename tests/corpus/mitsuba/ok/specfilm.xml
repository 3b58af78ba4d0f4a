<?xml version="1.0"?>
<!-- A spectral film: bands from value lists, kept in the order written, with a crop
     window and a box filter. -->
<scene version="3.0.0">
    <sensor type="perspective">
        <film type="specfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <integer name="crop_width" value="32"/>
            <spectrum name="nir_edge" value="700:0, 800:1, 830:0"/>
            <spectrum name="blue" value="400:0, 450:1, 500:0"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="sphere"/>
</scene>
