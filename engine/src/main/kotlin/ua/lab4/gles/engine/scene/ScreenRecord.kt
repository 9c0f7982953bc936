package ua.lab4.gles.engine.scene

import ua.lab4.gles.engine.camera.CoveredEdges

/**
 * What one phone screen shows, beside its PNG: the one JSON shape of `./lab4 screens` (docs/screens/\*.json) and of
 * the app's «Знімок для звіту» (report shot), which the screen composer and the report read. Pixels are the
 * screen's own (origin top left); rectangles are `[left, top, width, height]`; [time] is the animation time in
 * seconds the frame was drawn at (the Pyramid's turn); [snapshot] goes through [LabSnapshotCodec]. [json] writes the
 * keys always in the same order and numbers as Kotlin prints them (a non-finite one as 0), so a regenerated file is byte-identical.
 */
public data class ScreenRecord(
    val mode: Mode,
    val landscape: Boolean,
    /** The UI's language tag ("en", "uk"). */
    val language: String,
    /** The whole screen's size, pixels. */
    val deviceWidth: Int,
    val deviceHeight: Int,
    /** Pixels per dp. */
    val density: Float,
    /** The status bar's height and the navigation bar's thickness, pixels. */
    val statusBarInset: Int,
    val navigationBarInset: Int,
    /** The navigation bar is at the right (3 buttons, landscape) rather than at the bottom. */
    val navigationRight: Boolean,
    /** How the system bars look in the picture, in words. */
    val systemBars: String,
    val glRect: PixelBox,
    val hintRect: PixelBox,
    val toolbarRect: PixelBox,
    /** The light point's size the GL view draws, pixels (what the renderer's LightPoint.pixels gives). */
    val lightPointPixels: Float,
    /** What the engine was told the UI covers of the GL view. */
    val covered: CoveredEdges,
    /** The workbench panel is open. */
    val workbench: Boolean,
    /** The probed pixel in the GL view (x, y), or null when no probe is shown. */
    val probePixel: Pair<Int, Int>?,
    val time: Double,
    val snapshot: LabSnapshot
) {
    /** A rectangle in the screen's pixels. */
    public data class PixelBox(val left: Int, val top: Int, val width: Int, val height: Int) {
        internal fun json(): String = "[$left, $top, $width, $height]"
    }

    /** The record as the JSON object the screens and the report read, ending with a newline. */
    public fun json(): String {
        val probe = probePixel?.let { "[${it.first}, ${it.second}]" } ?: "null"
        val entries = listOf(
            "mode" to "\"${mode.name}\"",
            "orientation" to "\"${if (landscape) "landscape" else "portrait"}\"",
            "language" to JsonText.quoted(language),
            "device" to "[$deviceWidth, $deviceHeight]",
            "density" to number(density),
            "statusBarInset" to "$statusBarInset",
            "navigationBarInset" to "$navigationBarInset",
            "navigationBarSide" to "\"${if (navigationRight) "right" else "bottom"}\"",
            "systemBars" to JsonText.quoted(systemBars),
            "glRect" to glRect.json(),
            "hintRect" to hintRect.json(),
            "toolbarRect" to toolbarRect.json(),
            "lightPointPixels" to number(lightPointPixels),
            "covered" to "[${number(covered.right)}, ${number(covered.bottom)}]",
            "workbench" to "$workbench",
            "probePixel" to probe,
            "time" to if (time.isFinite()) "$time" else "0.0",
            "snapshot" to LabSnapshotCodec.json(snapshot).replace("\n", "\n  ")
        )
        return entries.joinToString(",\n", "{\n", "\n}\n") { (key, value) -> "  \"$key\": $value" }
    }

    private fun number(x: Float): String = JsonText.number(x)
}
