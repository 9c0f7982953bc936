package ua.lab4.gles.engine.lighting

import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertNotNull
import org.junit.jupiter.api.Assertions.assertNull
import org.junit.jupiter.api.Assertions.assertTrue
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

    @Test
    fun `every value's define is read by the lit shaders`() {
        val shaders = listOf("lighting.glsl", "lit.vert", "phong.frag").joinToString("\n") { name ->
            requireNotNull(javaClass.getResource("/ua/lab4/gles/shaders/$name")) { name }.readText()
        }
        for (define in ModelOption.ALL.flatMap { it.values }.mapNotNull { it.define }) {
            val read = Regex("#if(n?def)?\\s+(defined\\()?$define\\b|defined\\($define\\)")
            assertTrue(read.containsMatchIn(shaders), "no #ifdef $define in lighting.glsl, lit.vert or phong.frag")
        }
    }

    @Test
    fun `every value shows in the formula, by its notes or a case of LightingFormula`() {
        val all = LightingControls.of(Lighting.PYRAMID)
            .copy(ambientOn = true, diffuseOn = true, specularOn = true, attenuationOn = true)
        for (o in ModelOption.ALL) {
            for (v in o.values.drop(1)) {
                val shows = LightingFormula.of(all.with(v)) != LightingFormula.of(all)
                assertTrue(shows, "$o $v: the formula does not say it; declare its notes (or a LightingFormula case)")
            }
        }
    }
}
