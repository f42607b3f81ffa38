<connections>
    <!-- the via: 12.5 m at 8 m/s, slower than both edges, so vehicles brake for it and queue on it -->
    <connection from="in" to="out" fromLane="0" toLane="0" length="12.5" speed="8"/>
</connections>
