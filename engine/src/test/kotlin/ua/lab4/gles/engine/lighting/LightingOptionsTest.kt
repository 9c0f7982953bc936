package ua.lab4.gles.engine.lighting

import kotlin.math.pow
import net.jqwik.api.ForAll
import net.jqwik.api.Property
import net.jqwik.api.constraints.FloatRange
import org.joml.Vector3d
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test

/**
 * The options past the terms (issue 26): Blinn-Phong's N·H, the ambient term outside F(D), the variant as one value
 * (its defines, its normalised form), and the controls' saved form with the options (old 18-float snapshots still
 * read, garbage options refused).
 */
class LightingOptionsTest {
    private val point = Vector3d(0.3, 0.0, -0.2)
    private val normal = Vector3d(0.0, 1.0, 0.0)
    private val surface = Vector3f(0.9f, 0.5f, 0.2f)

    private fun full(reflection: ReflectionModel, ambient: AmbientPlacement, kq: Float, p: Float) = Lighting(
        LightingVariant.FULL_PHONG_ATTENUATED.with(reflection).with(ambient),
        ka = 0.3f,
        kd = 0.4f,
        ks = 0.3f,
        shininess = p,
        attenuation = kq,
        lightColor = Vector3f(1.5f, 1f, 0.5f)
    )

    @Property(tries = 300)
    fun `Blinn-Phong takes cos alpha = N dot H, written out here by hand`(
        @ForAll @FloatRange(min = -3f, max = 3f) lx: Float,
        @ForAll @FloatRange(min = 0.1f, max = 4f) ly: Float,
        @ForAll @FloatRange(min = -4f, max = 4f) ex: Float,
        @ForAll @FloatRange(min = 0.5f, max = 6f) ey: Float,
        @ForAll @FloatRange(min = 1f, max = 300f) p: Float
    ) {
        val light = Vector3d(lx.toDouble(), ly.toDouble(), 1.0)
        val eye = Vector3d(ex.toDouble(), ey.toDouble(), 2.0)
        val t = LightingModel.evaluate(
            full(ReflectionModel.BLINN_PHONG, AmbientPlacement.INSIDE_F, 0f, p),
            point,
            normal,
            light,
            eye,
            surface,
            PhongTerms()
        )
        val l = Vector3d(light).sub(point).normalize()
        val v = Vector3d(eye).sub(point).normalize()
        val h = Vector3d(l).add(v).normalize()
        val cos = maxOf(h.y, 0.0) // N = +y
        assertEquals(cos, t.cosAlpha, 1e-12)
        assertEquals(0.3f.toDouble() * cos.pow(p.toDouble()) * 1.5, t.specular.x, 1e-12)
        assertEquals(h.x, t.halfway.x, 1e-12)
    }

    @Property(tries = 200)
    fun `ambient outside F(D) is not dimmed, the other terms are, exactly as inside`(
        @ForAll @FloatRange(min = 0.05f, max = 2f) kq: Float,
        @ForAll @FloatRange(min = 0.2f, max = 4f) ly: Float
    ) {
        val light = Vector3d(0.5, ly.toDouble(), 0.5)
        val eye = Vector3d(0.0, 3.0, 3.0)
        fun terms(a: AmbientPlacement) = LightingModel.evaluate(
            full(ReflectionModel.PHONG, a, kq, 20f),
            point,
            normal,
            light,
            eye,
            surface,
            PhongTerms()
        )
        val inside = terms(AmbientPlacement.INSIDE_F)
        val outside = terms(AmbientPlacement.OUTSIDE_F)
        assertTrue(inside.attenuation < 1.0)
        assertEquals(0.3 * 0.9, outside.ambient.x, 1e-7, "Ka·Ca·Cp, no F")
        assertEquals(outside.ambient.x * inside.attenuation, inside.ambient.x, 1e-9, "inside: F·Ka·Ca·Cp")
        assertEquals(inside.diffuse.x, outside.diffuse.x, 0.0)
        assertEquals(inside.specular.x, outside.specular.x, 0.0)
    }

    @Test
    fun `the variant's defines name every option, and the modes' defaults need none`() {
        val every = LightingVariant(
            diffuse = true,
            specular = true,
            attenuated = true,
            options = ModelChoices.of(ReflectionModel.BLINN_PHONG, ShadingRate.PER_VERTEX, AmbientPlacement.OUTSIDE_F)
        )
        assertEquals(
            listOf("USE_DIFFUSE", "USE_SPECULAR", "USE_ATTENUATION", "USE_BLINN", "PER_VERTEX", "AMBIENT_OUTSIDE_F"),
            every.defines(highPrecision = false)
        )
        assertEquals(
            listOf("USE_DIFFUSE", "USE_ATTENUATION", "HIGHP"),
            LightingVariant.AMBIENT_DIFFUSE_ATTENUATED.defines(true)
        )
        val blinn = LightingVariant.FULL_PHONG_ATTENUATED.with(ReflectionModel.BLINN_PHONG)
        assertEquals("FULL_PHONG_ATTENUATED+BLINN_PHONG", blinn.name)
        assertEquals("AMBIENT_SPECULAR", LightingVariant.AMBIENT_SPECULAR.name)
    }

    @Test
    fun `an option with no effect on a variant is normalised away, so it shares a program`() {
        val specular = LightingControls.of(Lighting.SPECULAR).with(AmbientPlacement.OUTSIDE_F)
        assertEquals(LightingVariant.AMBIENT_SPECULAR, specular.toLighting().variant, "no F(D): nothing to place")
        val diffuse = LightingControls.of(Lighting.DIFFUSE).with(ReflectionModel.BLINN_PHONG)
        assertEquals(LightingVariant.AMBIENT_DIFFUSE_ATTENUATED, diffuse.toLighting().variant, "no highlight")
        // Today's three options (a new one multiplies this): 4 + 4 + 8 programs a switch can reach.
        val three = listOf(ModelOption.REFLECTION, ModelOption.SHADING, ModelOption.AMBIENT)
        val variants = LightingVariant.ALL.map { v ->
            v.copy(options = v.options.map { o, x -> if (o in three) x else o.values[0] })
        }
        assertEquals(16, variants.distinct().size, "4 + 4 + 8 programs a switch can reach with these three")
        val pyramid = LightingControls.of(Lighting.PYRAMID).with(ShadingRate.PER_VERTEX)
        assertEquals(ShadingRate.PER_VERTEX, pyramid.toLighting().variant.shading)
    }
}
