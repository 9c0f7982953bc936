package ua.lab4.gles.engine.scene

import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertArrayEquals
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertNull
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.lighting.AmbientPlacement
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.ModelChoices
import ua.lab4.gles.engine.lighting.ReflectionModel
import ua.lab4.gles.engine.lighting.ShadingRate

/**
 * The saved state's layouts as the app of 2026-12-24 writes them (main 92bc890), byte for byte, as test data: a
 * snapshot's entries (snapshot-2026-12-24.json, the report's committed workbench screen: `LabSnapshotCodec.json`),
 * the controls' 21 floats (options as indices) and the older 18 (no options), a scene's light (3 floats), its
 * added lights (5 + 7 per light) and Nine Cubes' camera (5 or 6). Whatever the saved state becomes (by name, not by
 * position: the controls are named entries now), an old Bundle or screen JSON must still read to these states.
 */
class SavedLayoutsTest {
    private val today: String =
        requireNotNull(javaClass.getResource("snapshot-2026-12-24.json")).readText().trimEnd('\n')

    /** The JSON of [LabSnapshotCodec.json] read back (its flat keys: strings, float arrays, booleans). */
    private fun parse(json: String): LabSnapshotCodec.Source {
        val entry = Regex("\"([^\"]+)\": (\"[^\"]*\"|\\[[^]]*]|true|false|[-0-9.eE]+)")
        val values = entry.findAll(json).associate { it.groupValues[1] to it.groupValues[2] }
        return object : LabSnapshotCodec.Source {
            override fun string(key: String) = values[key]?.takeIf { it.startsWith("\"") }?.trim('"')

            override fun float(key: String) = values[key]?.toFloatOrNull()

            override fun floats(key: String) = values[key]?.takeIf { it.startsWith("[") }?.trim('[', ']')
                ?.split(",")?.map { it.trim() }?.filter { it.isNotEmpty() }?.map { it.toFloat() }?.toFloatArray()

            override fun boolean(key: String) = values[key]?.takeIf { it == "true" || it == "false" }?.toBoolean()
        }
    }

    @Test
    fun `today's snapshot reads into the lab it was taken of, and the writer gives its bytes back but the controls`() {
        val snapshot = checkNotNull(LabSnapshotCodec.read(parse(today)))
        val lab = LightingLab().apply {
            resize(1080, 2400)
            restore(snapshot)
        }
        assertEquals(Mode.PYRAMID, lab.mode)
        assertTrue(lab.probing)
        assertEquals(Vector3f(0.6f, 1.4f, 1.4f), Vector3f(lab.scenes.getValue(Mode.PYRAMID).light))
        assertEquals(lab.scenes.getValue(Mode.PYRAMID).defaultControls, lab.scenes.getValue(Mode.PYRAMID).controls)
        assertTrue(lab.scenes.getValue(Mode.PYRAMID).probe.active)
        // Nine Cubes was saved at its start view (last float 1), which the restored lab frames for its own view size.
        val startView = Regex("\n {2}\"scene.NINE_CUBES\": \\[[^]]*, 1.0]")
        val again = LabSnapshotCodec.json(lab.snapshot())
        assertTrue(startView.containsMatchIn(again), again)
        // The controls: one positional array a mode then, named entries now, which read back the same.
        val positional = Regex("\n {2}\"controls\\.[A-Z_]+\": \\[[^]]*],")
        val named = Regex("\n {2}\"controls\\.[A-Z_]+\\.\\w+\": [^\n]*,")
        assertEquals(4, positional.findAll(today).count())
        assertEquals(0, positional.findAll(again).count())
        assertEquals(
            today.replace(startView, "").replace(positional, ""),
            again.replace(startView, "").replace(named, "")
        )
        val read = checkNotNull(LabSnapshotCodec.read(parse(again)))
        for (m in Mode.entries) assertEquals(lab.scenes.getValue(m).controls, read.controls[m], "$m")
    }

    @Test
    fun `the controls' 21 floats of today and the 18 of before the options read as they were written`() {
        val pyramid = floatArrayOf(
            0.3f, 0.4f, 0.3f, 200f, 0.2f, 2f, 1f, 1f, 1f, 1f, 1f, 0.5f, 0f, 1f, 0.25f, 0.45f, 0.9f, 0f
        )
        val old = checkNotNull(LegacyControls.read(pyramid))
        assertEquals(0.5f, old.lightColor.y())
        assertEquals(Vector3f(0.25f, 0.45f, 0.9f), old.surfaceColor)
        assertEquals(ModelChoices.DEFAULT, old.options, "every option at its default")
        val todays = pyramid + floatArrayOf(1f, 1f, 1f) // Blinn-Phong, per vertex, ambient outside F(D)
        val set = checkNotNull(LegacyControls.read(todays))
        val expected = old.with(
            ReflectionModel.BLINN_PHONG
        ).with(ShadingRate.PER_VERTEX).with(AmbientPlacement.OUTSIDE_F)
        assertEquals(expected, set)
        val named = LightingControls(
            ka = 0.3f, kd = 0.4f, ks = 0.3f, shininess = 200f, kq = 0.2f, intensity = 2f,
            ambientOn = true, diffuseOn = true, specularOn = true, attenuationOn = true,
            lightColor = Vector3f(1f, 0.5f, 0f), surfaceColor = Vector3f(0.25f, 0.45f, 0.9f)
        )
        assertEquals(named, old, "each float where the 18-float layout put it")
    }

    @Test
    fun `an old layout of another size, a value out of range or an option not an index of its values is refused`() {
        val todays = floatArrayOf(0.3f, 0.4f, 0.3f, 200f, 0.2f, 2f, 1f, 1f, 1f, 1f, 1f, 1f, 1f, 0f, 0f, 0f, 0f, 0f) +
            floatArrayOf(0f, 0f, 0f)
        checkNotNull(LegacyControls.read(todays))
        for (size in listOf(0, 3, 17, 19, 20, 22)) {
            assertNull(LegacyControls.read(FloatArray(size) { todays.getOrElse(it) { 0f } }), "$size floats")
        }
        assertNull(LegacyControls.read(todays.copyOf().also { it[0] = Float.NaN }), "Ka NaN")
        assertNull(LegacyControls.read(todays.copyOf().also { it[3] = 0f }), "p below 1")
        for (bad in listOf(2f, -1f, 0.5f, Float.NaN, Float.POSITIVE_INFINITY)) {
            for (slot in 18..20) {
                assertNull(LegacyControls.read(todays.copyOf().also { it[slot] = bad }), "$slot = $bad")
            }
        }
    }

    @Test
    fun `a scene's saved lights and Nine Cubes' saved camera read as they were written`() {
        val lab = LightingLab()
        val pyramid = lab.scenes.getValue(Mode.PYRAMID)
        val two = floatArrayOf(0.6f, 1.4f, 1.4f, 2f, 1f, -0.6f, 1.4f, 1.4f, 1f, 0.5f, 0f, 1.5f)
        pyramid.restoreState(two)
        assertEquals(2, pyramid.lightCount)
        assertEquals(1, pyramid.selectedLight)
        assertEquals(Vector3f(1f, 0.5f, 0f), Vector3f(pyramid.lightHue(1)))
        assertEquals(1.5f, pyramid.lightIntensity(1))
        assertArrayEquals(two, pyramid.saveState())
        val one = floatArrayOf(0.2f, 1.1f, -0.3f)
        pyramid.restoreState(one)
        assertArrayEquals(one, pyramid.saveState())
        val cubes = lab.scenes.getValue(Mode.NINE_CUBES)
        val flown = floatArrayOf(2.1895888f, 0.5025871f, 9.868404f, -11.643432f, -23.713778f)
        cubes.restoreState(flown)
        assertArrayEquals(flown + 0f, cubes.saveState(), "5 floats (before the start-view flag): a flown camera")
        cubes.restoreState(flown + 1f)
        assertEquals(1f, cubes.saveState()[5], "6 floats, the last 1: the start view")
    }
}
