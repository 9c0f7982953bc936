package ua.lab4.gles.engine.lighting

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertNotNull
import org.junit.jupiter.api.Assertions.assertNull
import org.junit.jupiter.api.Test

/** Each option's declaration is whole, and the one rule of when it matters is what the variant, formula and hint see. */
class ModelOptionTest {
    @Test
    fun `every declaration is whole and its names are its own`() {
        for (o in ModelOption.ALL) {
            assertNull(o.values[0].define, "$o: the assignment's choice needs no define")
            o.values.drop(1).forEach { assertNotNull(it.define, "$o $it") }
            assertEquals(o.values.size, o.words.size, "$o: a word per value")
            assertEquals(o.values.size, o.hints.size, "$o: a hint (or null) per value")
            assertNull(o.hints[0], "$o: the default needs no hint")
        }
        for (names in listOf<
            (
                ModelOption<*>
            ) -> Any
            >({ it.id }, { it.jsonKey }, { it.previewKey }, { it.benchLabel })) {
            assertEquals(ModelOption.ALL.size, ModelOption.ALL.map(names).toSet().size, "unique")
        }
        assertEquals(ModelOption.ALL.toSet(), ModelOption.SHOWN.toSet())
        assertEquals(ModelOption.ALL.size, ModelOption.SHOWN.size)
        val defines = ModelOption.ALL.flatMap { it.values.drop(1) }.map { it.define }
        assertEquals(defines.size, defines.toSet().size, "each define selects one value: $defines")
    }

    @Test
    fun `the reflection model matters only with a highlight, the ambient placement only with F(D), lights force it`() {
        val blinn = ReflectionModel.BLINN_PHONG
        val diffuse = LightingVariant.AMBIENT_DIFFUSE_ATTENUATED
        val specular = LightingVariant.AMBIENT_SPECULAR
        assertEquals(ReflectionModel.PHONG, ModelOption.REFLECTION.drawn(diffuse.with(blinn)))
        assertEquals(blinn, ModelOption.REFLECTION.drawn(specular.with(blinn)))
        val outside = AmbientPlacement.OUTSIDE_F
        assertEquals(AmbientPlacement.INSIDE_F, ModelOption.AMBIENT.drawn(specular.with(outside)))
        assertEquals(outside, ModelOption.AMBIENT.drawn(diffuse.copy(lights = 2)))
        val perVertex = ShadingRate.PER_VERTEX
        assertEquals(perVertex, ModelOption.SHADING.drawn(specular.copy(specular = false, lights = 3).with(perVertex)))
        val c = LightingControls.of(Lighting.DIFFUSE).with(blinn).with(outside)
        assertEquals(c.toLighting().variant.reflection, ModelOption.REFLECTION.drawn(c, 1))
        assertEquals(c.toLighting(2).variant.ambient, ModelOption.AMBIENT.drawn(c, 2))
    }

    @Test
    fun `words parse in any case, and a word no option knows names the words it does`() {
        assertEquals(ReflectionModel.BLINN_PHONG, ModelOption.REFLECTION.parse(" Blinn "))
        val e = runCatching { ModelOption.SHADING.parse("pixel") }.exceptionOrNull()
        assertEquals("--shading wants fragment|vertex, got pixel", e?.message)
    }
}
