<?xml version="1.0" encoding="utf-8"?>
<!-- Launcher icon: a lit red pyramid under a bright point light, on a dark tile. -->
<vector xmlns:android="http://schemas.android.com/apk/res/android"
    android:width="48dp"
    android:height="48dp"
    android:viewportWidth="48"
    android:viewportHeight="48">
    <path android:fillColor="#FF101018" android:pathData="M8,2h32a6,6 0,0 1,6 6v32a6,6 0,0 1,-6 6h-32a6,6 0,0 1,-6 -6v-32a6,6 0,0 1,6 -6z" />
    <path android:fillColor="#FF7A1E14" android:pathData="M24,14L10,38H24Z" />
    <path android:fillColor="#FFE6503A" android:pathData="M24,14L38,38H24Z" />
    <path android:fillColor="#FFFFF2A0" android:pathData="M34,6a4,4 0,1 1,0 8a4,4 0,1 1,0 -8z" />
</vector>
