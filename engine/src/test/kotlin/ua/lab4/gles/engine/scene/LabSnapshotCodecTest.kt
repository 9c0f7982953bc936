package ua.lab4.gles.engine.scene

import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertArrayEquals
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertNull
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.ModelOption
import ua.lab4.gles.engine.lighting.ReflectionModel

/** The one encoding of the lab's saved state: what [LabSnapshotCodec.write] puts, [LabSnapshotCodec.read] gets back. */
class LabSnapshotCodecTest {
    private fun changedLab() = LightingLab().apply {
        resize(1080, 2400)
        select(Mode.PYRAMID)
        touch(500f, 900f, 1, newGesture = true)
        touch(620f, 1000f, 1)
        setControls(scene.controls.copy(ka = 0.7f))
        probing = true
    }

    @Test
    fun `a snapshot written and read back is the same`() {
        val saved = changedLab().snapshot()
        val store = MapStore()
        LabSnapshotCodec.write(saved, store)
        val read = LabSnapshotCodec.read(store)!!
        assertEquals(saved.mode, read.mode)
        assertEquals(saved.probing, read.probing)
        for (m in Mode.entries) {
            assertArrayEquals(saved.sceneStates.getValue(m), read.sceneStates.getValue(m), "$m scene")
            assertEquals(saved.controls.getValue(m), read.controls.getValue(m), "$m controls")
            assertArrayEquals(saved.probes.getValue(m), read.probes.getValue(m), "$m probe")
        }
        assertEquals("PYRAMID", store.values["mode"])
        assertEquals(true, store.values["probing"])
    }

    @Test
    fun `the controls are saved by name, every option as its word, no positional layout`() {
        val lab = LightingLab().apply {
            select(Mode.PYRAMID)
            setControls(scene.controls.copy(ka = 0.7f).with(ReflectionModel.BLINN_PHONG))
        }
        val store = MapStore()
        LabSnapshotCodec.write(lab.snapshot(), store)
        assertEquals(0.7f, store.values["controls.PYRAMID.ka"])
        for (option in ModelOption.ALL) {
            assertTrue(store.values["controls.PYRAMID.${option.id}"] in option.words, option.id)
        }
        assertEquals("blinn", store.values["controls.PYRAMID.reflection"])
        assertNull(store.values["controls.PYRAMID"])
    }

    @Test
    fun `a mode's controls saved today's way or the old way read, unreadable ones as null, absent ones not at all`() {
        val controls = changedLab().scene.controls
        val store = MapStore()
        SavedControls.write(controls, "controls.PYRAMID.", store)
        val diffuse = floatArrayOf(0.3f, 0.7f, 0.3f, 200f, 1f, 1f, 1f, 1f, 0f, 1f, 1f, 1f, 1f, 0f, 0f, 0f, 0f, 0f)
        store.putFloats("controls.DIFFUSE", diffuse)
        store.putFloats("controls.SPECULAR", floatArrayOf(1f, Float.NaN))
        store.putString("controls.NINE_CUBES.ka", "0.3")
        store.putString("mode", "PYRAMID")
        val read = LabSnapshotCodec.read(store)!!.controls
        assertEquals(controls, read[Mode.PYRAMID])
        assertEquals(0.7f, read.getValue(Mode.DIFFUSE)!!.kd)
        assertTrue(Mode.SPECULAR in read && read[Mode.SPECULAR] == null, "a broken old array: the mode's defaults")
        assertTrue(Mode.NINE_CUBES in read && read[Mode.NINE_CUBES] == null, "a named entry of the wrong kind")
        store.values.keys.removeAll { it.startsWith("controls.") }
        assertEquals(emptyMap<Mode, Any?>(), LabSnapshotCodec.read(store)!!.controls)
    }

    @Test
    fun `the controls' names are the JSON's keys, one a line, the options last as words`() {
        val c = LightingControls(
            ka = 0.3f, kd = 0.4f, ks = 0.7f, shininess = 200f, kq = 1f, intensity = 1f,
            ambientOn = true, diffuseOn = false, specularOn = true, attenuationOn = false,
            surfaceColor = Vector3f(1f, 0.5f, 0f)
        )
        val json = LabSnapshotCodec.json(LabSnapshot(Mode.SPECULAR, emptyMap(), mapOf(Mode.SPECULAR to c)))
        val entries = listOf(
            "ka\": 0.3", "kd\": 0.4", "ks\": 0.7", "shininess\": 200.0", "kq\": 1.0", "intensity\": 1.0",
            "ambientOn\": true", "diffuseOn\": false", "specularOn\": true", "attenuationOn\": false",
            "lightColor\": [1.0, 1.0, 1.0]", "surfaceColor\": [1.0, 0.5, 0.0]", "ambientFollowsLight\": false"
        ).plus(ModelOption.ALL.map { "${it.id}\": \"${it.words[0]}\"" }).map { "\"controls.SPECULAR.$it" }
        assertEquals("reflection\": \"phong\"", entries[13].substringAfter("SPECULAR."), "the options in ALL's order")
        val expected = (listOf("\"mode\": \"SPECULAR\"") + entries + "\"probing\": false")
            .joinToString(",\n", "{\n", "\n}") { "  $it" }
        assertEquals(expected, json)
    }

    @Test
    fun `no mode or an unknown one reads as nothing`() {
        assertNull(LabSnapshotCodec.read(MapStore()))
        assertNull(LabSnapshotCodec.read(MapStore().apply { putString("mode", "SQUARE") }))
    }

    @Test
    fun `the JSON holds the same entries`() {
        val snapshot = LabSnapshot(Mode.DIFFUSE, mapOf(Mode.DIFFUSE to floatArrayOf(1f, 2.5f, 1e-5f)), probing = true)
        assertEquals(
            "{\n  \"mode\": \"DIFFUSE\",\n  \"scene.DIFFUSE\": [1.0, 2.5, 1.0e-5],\n  \"probing\": true\n}",
            LabSnapshotCodec.json(snapshot)
        )
    }
}
