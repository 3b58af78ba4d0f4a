<?xml version="1.0" encoding="utf-8"?>
<!--
  A metameric pair beside a white patch: left, a smooth reflectance; middle, the same plus a
  metameric black for D65 (a sum of Gaussian bumps with zero D65-weighted CIE 1931 tristimulus
  values). They match under D65 and part under A and FL11:
    spektral render scenes/metamer-pair.xml --illuminant A
  (tests/illuminant.rs measures CIEDE2000 between the rendered patches, relative to the white).
-->
<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="2"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="30"/>
        <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="48"/>
            <integer name="height" value="16"/>
            <string name="pixel_format" value="xyz"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.4"/><translate x="-1"/></transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="360:0.25724, 370:0.27809, 380:0.30092, 390:0.32512, 400:0.35000, 410:0.37488, 420:0.39908, 430:0.42191, 440:0.44276, 450:0.46103, 460:0.47622, 470:0.48792, 480:0.49579, 490:0.49962, 500:0.49931, 510:0.49486, 520:0.48639, 530:0.47415, 540:0.45846, 550:0.43977, 560:0.41859, 570:0.39551, 580:0.37117, 590:0.34624, 600:0.32141, 610:0.29738, 620:0.27481, 630:0.25432, 640:0.23648, 650:0.22179, 660:0.21065, 670:0.20337, 680:0.20016, 690:0.20110, 700:0.20616, 710:0.21521, 720:0.22800, 730:0.24417, 740:0.26327, 750:0.28478, 760:0.30809, 770:0.33256, 780:0.35752, 790:0.38227, 800:0.40612, 810:0.42842, 820:0.44855, 830:0.46594"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.4"/></transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="360:0.25500, 370:0.27267, 380:0.28982, 390:0.30574, 400:0.32131, 410:0.33903, 420:0.36172, 430:0.39049, 440:0.42352, 450:0.45667, 460:0.48561, 470:0.50784, 480:0.52328, 490:0.53322, 500:0.53816, 510:0.53646, 520:0.52506, 530:0.50193, 540:0.46822, 550:0.42844, 560:0.38844, 570:0.35260, 580:0.32216, 590:0.29619, 600:0.27497, 610:0.26340, 620:0.27108, 630:0.30738, 640:0.37307, 650:0.45361, 660:0.52106, 670:0.54722, 680:0.52070, 690:0.45435, 700:0.37625, 710:0.31246, 720:0.27535, 730:0.26381, 740:0.27021, 750:0.28687, 760:0.30862, 770:0.33268, 780:0.35754, 790:0.38227, 800:0.40612, 810:0.42842, 820:0.44855, 830:0.46594"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.4"/><translate x="1"/></transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="1"/></bsdf>
    </shape>
    <!-- a large light behind the camera, facing the patches -->
    <shape type="rectangle">
        <transform name="to_world"><scale value="20"/><rotate y="1" angle="180"/><translate z="6"/></transform>
        <emitter type="area"><rgb name="radiance" value="1, 1, 1"/></emitter>
    </shape>
</scene>
