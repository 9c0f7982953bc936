package ua.lab4.gles.engine.scene

import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertNull
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import ua.lab4.gles.engine.lighting.Lighting
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.ModelOption

/**
 * The controls saved by name ([SavedControls]): every value of every option round-trips with no code naming the
 * option, an option missing from what was saved reads as its default, and anything broken reads as null (the
 * mode's defaults), never as an exception.
 */
class SavedControlsTest {
    private val prefix = "controls.PYRAMID."

    private val set = LightingControls.of(Lighting.PYRAMID).copy(
        ka = 0.1f,
        lightColor = Vector3f(0f, 1f, 0.5f),
        surfaceColor = Vector3f(1f, 1f, 0f),
        ambientFollowsLight = true
    )

    private fun saved(c: LightingControls) = MapStore().also { SavedControls.write(c, prefix, it) }

    @Test
    fun `every value of every option comes back, with the colours, switches and coefficients`() {
        for (c in listOf(set, set.copy(surfaceColor = null), LightingControls.of(Lighting.NINE_CUBES))) {
            assertEquals(c, SavedControls.read(saved(c), prefix))
        }
        for (option in ModelOption.ALL) {
            for (value in option.values) {
                val c = set.with(value)
                assertEquals(c, SavedControls.read(saved(c), prefix), "$option = $value")
            }
        }
    }

    @Test
    fun `an option not saved reads as its default, an unknown word as nothing`() {
        val c = ModelOption.ALL.fold(set) { acc, o -> acc.with(o.values.last()) }
        for (option in ModelOption.ALL) {
            val store = saved(c).apply { values.remove(prefix + option.id) }
            val read = SavedControls.read(store, prefix)
            assertEquals(c.copy(options = c.options.map { o, v -> if (o === option) o.values[0] else v }), read)
            store.putString(prefix + option.id, "sideways")
            assertNull(SavedControls.read(store, prefix), "$option = sideways")
        }
    }

    @Test
    fun `a field missing, of the wrong kind or out of range reads as null`() {
        for (name in SavedControls.FIELDS - "surfaceColor") {
            assertNull(SavedControls.read(saved(set).apply { values.remove(prefix + name) }, prefix), "no $name")
            assertNull(SavedControls.read(saved(set).apply { values[prefix + name] = "x" }, prefix), "$name = x")
        }
        val broken = listOf(
            "ka" to Float.NaN,
            "shininess" to 0f,
            "kq" to 99f,
            "intensity" to -1f
        )
        for ((name, x) in broken) {
            assertNull(SavedControls.read(saved(set).apply { putFloat(prefix + name, x) }, prefix), "$name = $x")
        }
        for (rgb in listOf(floatArrayOf(1f, 1f), floatArrayOf(2f, 0f, 0f), floatArrayOf(Float.NaN, 0f, 0f))) {
            assertNull(SavedControls.read(saved(set).apply { putFloats(prefix + "lightColor", rgb) }, prefix))
            assertNull(SavedControls.read(saved(set).apply { putFloats(prefix + "surfaceColor", rgb) }, prefix))
        }
    }

    @Test
    fun `no option's id is one of the fields' names, and what is saved is seen as there`() {
        for (option in ModelOption.ALL) assertTrue(option.id !in SavedControls.FIELDS, option.id)
        assertTrue(SavedControls.present(saved(set), prefix))
        assertTrue(!SavedControls.present(saved(set), "controls.DIFFUSE."))
    }
}
