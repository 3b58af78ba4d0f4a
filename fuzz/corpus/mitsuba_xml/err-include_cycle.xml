<scene version="3.0.0">
    <include filename="inc/cycle_a.xml"/>
</scene>
