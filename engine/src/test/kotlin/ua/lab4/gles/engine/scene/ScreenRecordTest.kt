package ua.lab4.gles.engine.scene

import java.io.File
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.camera.CoveredEdges
import ua.lab4.gles.engine.lighting.ModelOption

/**
 * The phone screens' JSON has one writer: [ScreenRecord.json] gives back a committed `./lab4 screens` file byte for
 * byte from the values written in it but the controls, which the committed files (written before 2026-12-25) hold
 * as positional arrays and the writer now names (regenerating docs/screens rewrites only those lines), and stays
 * JSON for odd input.
 */
class ScreenRecordTest {
    /** The controls' last three floats in the committed layout: Phong, per fragment, ambient inside F(D). */
    private val o = floatArrayOf(0f, 0f, 0f)

    private val repo = listOf(File(".."), File(".")).first { File(it, "docs/screens").isDirectory }

    private val snapshot = LabSnapshot(
        Mode.PYRAMID,
        mapOf(
            Mode.DIFFUSE to floatArrayOf(0f, 0.8f, 0f),
            Mode.SPECULAR to floatArrayOf(0f, 1f, 0f),
            Mode.PYRAMID to floatArrayOf(0.6f, 1.4f, 1.4f),
            Mode.NINE_CUBES to floatArrayOf(2.1895888f, 0.5025871f, 9.868404f, -11.643432f, -23.713778f, 1f)
        ),
        mapOf(
            Mode.DIFFUSE to
                legacy(0.3f, 0.7f, 0.3f, 200f, 1f, 1f, 1f, 1f, 0f, 1f, 1f, 1f, 1f, 0f, 0f, 0f, 0f, 0f),
            Mode.SPECULAR to
                legacy(0.3f, 0.4f, 0.7f, 200f, 1f, 1f, 1f, 0f, 1f, 0f, 1f, 1f, 1f, 0f, 0f, 0f, 0f, 0f),
            Mode.PYRAMID to
                legacy(0.3f, 0.4f, 0.3f, 200f, 0.2f, 2f, 1f, 1f, 1f, 1f, 1f, 1f, 1f, 0f, 0f, 0f, 0f, 0f),
            Mode.NINE_CUBES to
                legacy(0.3f, 0.7f, 0.3f, 200f, 0.1f, 2.8f, 1f, 1f, 0f, 1f, 1f, 1f, 1f, 0f, 0f, 0f, 0f, 1f)
        ),
        mapOf(
            Mode.DIFFUSE to floatArrayOf(),
            Mode.SPECULAR to floatArrayOf(),
            Mode.PYRAMID to floatArrayOf(0f, 0.24185064f, 0.6146851f, 0.54001766f, 0f, 0.6476484f, 0.7619393f),
            Mode.NINE_CUBES to floatArrayOf()
        ),
        probing = true
    )

    private val record = ScreenRecord(
        mode = Mode.PYRAMID,
        landscape = false,
        language = "uk",
        deviceWidth = 1233,
        deviceHeight = 2742,
        density = 3f,
        statusBarInset = 72,
        navigationBarInset = 144,
        navigationRight = false,
        systemBars = "status bar transparent over the app's toolbar; " +
            "3-button navigation bar with a translucent dark scrim",
        glRect = ScreenRecord.PixelBox(0, 240, 1233, 2358),
        hintRect = ScreenRecord.PixelBox(0, 1602, 1233, 289),
        toolbarRect = ScreenRecord.PixelBox(0, 0, 1233, 240),
        lightPointPixels = 30f,
        covered = CoveredEdges(180f, 954f),
        workbench = true,
        probePixel = 606 to 624,
        time = 0.2,
        snapshot = snapshot
    )

    /** The controls of the committed layout's first 18 [floats], the options at their defaults ([o]). */
    private fun legacy(vararg floats: Float) = checkNotNull(LegacyControls.read(floats + o))

    @Test
    fun `the committed workbench screen's JSON comes back byte for byte but its controls, now named`() {
        val committed = File(repo, "docs/screens/report/workbench-1-uk.json").readText()
        val positional = Regex("\n {4}\"controls\\.([A-Z_]+)\": \\[([^]]*)],")
        val named = Regex("\n {4}\"controls\\.[A-Z_]+\\.\\w+\": [^\n]*,")
        val json = record.json()
        assertEquals(committed.replace(positional, ""), json.replace(named, ""))
        val saved = positional.findAll(committed).associate { m ->
            val floats = m.groupValues[2].split(", ").map { it.toFloat() }.toFloatArray()
            Mode.valueOf(m.groupValues[1]) to checkNotNull(LegacyControls.read(floats))
        }
        assertEquals(snapshot.controls, saved)
        val perMode = SavedControls.FIELDS.size - 1 + ModelOption.ALL.size
        assertEquals(4 * perMode, named.findAll(json).count(), "every field but the surface colour, every option")
    }

    @Test
    fun `no probe is null, landscape with 3 buttons puts the bar at the right, text and numbers stay JSON`() {
        val json = record.copy(
            landscape = true,
            navigationRight = true,
            probePixel = null,
            systemBars = "a \"quoted\" \\ word",
            time = Double.NaN,
            covered = CoveredEdges(Float.POSITIVE_INFINITY, 1f)
        ).json()
        assertTrue(json.contains("\"orientation\": \"landscape\",\n"), json)
        assertTrue(json.contains("\"navigationBarSide\": \"right\",\n"), json)
        assertTrue(json.contains("\"probePixel\": null,\n"), json)
        assertTrue(json.contains("\"systemBars\": \"a \\\"quoted\\\" \\\\ word\",\n"), json)
        assertTrue(json.contains("\"time\": 0.0,\n"), json)
        assertTrue(json.contains("\"covered\": [0.0, 1.0],\n"), json)
    }
}
