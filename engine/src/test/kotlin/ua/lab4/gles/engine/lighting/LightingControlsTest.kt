package ua.lab4.gles.engine.lighting

import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.assertThrows

class LightingControlsTest {
    private val modes = listOf(Lighting.DIFFUSE, Lighting.SPECULAR, Lighting.PYRAMID, Lighting.NINE_CUBES)

    @Test
    fun `a mode's own controls draw exactly its lighting`() {
        for (l in modes) {
            val drawn = LightingControls.of(l).toLighting()
            assertEquals(l.variant, drawn.variant, "$l")
            assertEquals(l.ka, drawn.ka)
            assertEquals(if (l.variant.diffuse) l.kd else 0f, drawn.kd)
            assertEquals(if (l.variant.specular) l.ks else 0f, drawn.ks)
            if (l.variant.specular) assertEquals(l.shininess, drawn.shininess)
            if (l.variant.attenuated) assertEquals(l.attenuation, drawn.attenuation)
            assertEquals(l.lightColor, drawn.lightColor)
            assertEquals(l.ambientColor, drawn.ambientColor)
        }
    }

    @Test
    fun `a term switched off adds nothing but keeps its value, and odd combinations use the full shader`() {
        val pyramid = LightingControls.of(Lighting.PYRAMID)
        val noDiffuse = pyramid.copy(diffuseOn = false)
        assertEquals(0.4f, noDiffuse.kd)
        val l = noDiffuse.toLighting()
        assertEquals(0f, l.kd)
        assertEquals(LightingVariant.FULL_PHONG_ATTENUATED, l.variant, "ambient + specular + F(D) has no own shader")
        assertEquals(0f, pyramid.copy(attenuationOn = false).toLighting().attenuation, "F = 1: kq 0")
        assertEquals(0f, pyramid.copy(ambientOn = false).toLighting().ka)
        assertEquals(
            LightingVariant.AMBIENT_SPECULAR,
            pyramid.copy(diffuseOn = false, attenuationOn = false).toLighting().variant
        )
        // Switched on again, the diffuse mode's dormant specular shows at once: the Pyramid's Ks and p.
        val diffuse = LightingControls.of(Lighting.DIFFUSE).copy(specularOn = true).toLighting()
        assertTrue(diffuse.ks > 0f && diffuse.shininess > 1f)
        assertEquals(Lighting.PYRAMID.ks to Lighting.PYRAMID.shininess, diffuse.ks to diffuse.shininess)
        assertEquals(Lighting.PYRAMID.kd, LightingControls.of(Lighting.SPECULAR).kd)
    }

    @Test
    fun `the light's C is its colour times I, and Nine Cubes' ambient follows it`() {
        val cubes = LightingControls.of(Lighting.NINE_CUBES)
        assertTrue(cubes.ambientFollowsLight)
        assertEquals(2.8f, cubes.intensity)
        val red = cubes.copy(lightColor = Vector3f(1f, 0f, 0f), intensity = 2f).toLighting()
        assertEquals(Vector3f(2f, 0f, 0f), red.lightColor)
        assertEquals(Vector3f(2f, 0f, 0f), red.ambientColor)
        val pyramid = LightingControls.of(Lighting.PYRAMID).copy(lightColor = Vector3f(0f, 1f, 1f)).toLighting()
        assertEquals(Vector3f(0f, 2f, 2f), pyramid.lightColor)
        assertEquals(Vector3f(1f), pyramid.ambientColor, "elsewhere Ca stays white")
        assertEquals(Vector3f(0f, 1f, 1f), pyramid.pointColor, "the point in the light's hue at full brightness")
        val off = LightingControls.of(Lighting.PYRAMID).copy(intensity = 0f).toLighting()
        assertTrue(off.pointColor.x() > 0.2f, "a light turned down to 0 is still drawn, dim: ${off.pointColor}")
    }

    @Test
    fun `values out of range are refused with a message`() {
        val c = LightingControls.of(Lighting.PYRAMID)
        for (bad in listOf<() -> Any>(
            { c.copy(ka = 1.5f) },
            { c.copy(kd = -0.1f) },
            { c.copy(ks = Float.NaN) },
            { c.copy(shininess = 0.5f) },
            { c.copy(shininess = 1001f) },
            { c.copy(kq = 2.5f) },
            { c.copy(intensity = Float.POSITIVE_INFINITY) },
            { c.copy(lightColor = Vector3f(1.2f, 0f, 0f)) },
            { c.copy(surfaceColor = Vector3f(0f, -1f, 0f)) }
        )) {
            val e = assertThrows<IllegalArgumentException> { bad() }
            assertTrue(e.message!!.isNotBlank())
        }
    }

    @Test
    fun `presets are the assignment's sets`() {
        val defaults = LightingControls.of(Lighting.PYRAMID)
        val current = defaults.copy(shininess = 50f)
        fun weights(p: LightingPreset) = p.applyTo(current, defaults).toLighting().let { Triple(it.ka, it.kd, it.ks) }
        assertEquals(Triple(0f, 1f, 0f), weights(LightingPreset.DIFFUSE_ONLY))
        assertEquals(Triple(0.5f, 0.5f, 0f), weights(LightingPreset.DIFFUSE_AMBIENT))
        assertEquals(Triple(0.5f, 0.3f, 0.2f), weights(LightingPreset.ALL_THREE))
        assertEquals(50f, LightingPreset.ALL_THREE.applyTo(current, defaults).shininess, "p is kept")
        assertEquals(defaults, LightingPreset.MODE_DEFAULT.applyTo(current, defaults))
        val cyan = LightingPreset.CYAN_ON_YELLOW.applyTo(current, defaults)
        assertEquals(Vector3f(0f, 1f, 1f), cyan.lightColor)
        assertEquals(Vector3f(1f, 1f, 0f), cyan.surfaceColor)
        // The assignment's example: a lit point of the yellow surface has no red and no blue, only green.
        val t = LightingModel.evaluate(
            cyan.toLighting(),
            org.joml.Vector3d(0.0),
            org.joml.Vector3d(0.0, 1.0, 0.0),
            org.joml.Vector3d(0.0, 1.0, 0.0),
            org.joml.Vector3d(0.0, 2.0, 1.0),
            cyan.surfaceColor!!,
            PhongTerms()
        )
        assertEquals(0.0, t.color.x, 0.0)
        assertEquals(0.0, t.color.z, 0.0)
        assertTrue(t.color.y > 0.5)
        assertEquals(LightingPreset.CYAN_ON_YELLOW, LightingPreset.ofCliName("cyan-on-yellow"))
    }
}
