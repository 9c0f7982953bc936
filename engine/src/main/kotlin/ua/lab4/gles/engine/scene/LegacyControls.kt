package ua.lab4.gles.engine.scene

import org.joml.Vector3f
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.ModelChoices
import ua.lab4.gles.engine.lighting.ModelOption
import ua.lab4.gles.engine.lighting.ShaderOption

/**
 * The one reader of the positional layouts the app saved up to 2026-12-24 under `controls.<MODE>` (old Bundles,
 * report shots and the committed docs/screens JSON; [SavedControls] writes names instead). 18 floats: Ka, Kd, Ks, p,
 * kq, I; the ambient, diffuse, specular and F(D) switches (1 = on); the light colour (3); 1 if a surface colour
 * follows, then it (3, zeros when none); 1 if the ambient follows the light. 21 floats: the same, then the
 * reflection model, the shading rate and the ambient's place as indices of their values (0 = the default). The
 * layouts are frozen: nothing new is ever written this way.
 */
internal object LegacyControls {
    private const val OLD_FLOATS = 18

    /** The options of the 21-float layout, in its order (frozen: not [ModelOption.ALL], which may grow). */
    private val OPTIONS: List<ModelOption<*>> = listOf(ModelOption.REFLECTION, ModelOption.SHADING, ModelOption.AMBIENT)

    /**
     * The controls in [f], any option it does not hold at its default; null when it is neither 18 nor 21 floats,
     * holds a value out of range, or an option that is not exactly an index of its values.
     */
    fun read(f: FloatArray): LightingControls? {
        if (f.size != OLD_FLOATS && f.size != OLD_FLOATS + OPTIONS.size) return null
        var options = ModelChoices.DEFAULT
        for (i in 0 until f.size - OLD_FLOATS) {
            options = options.with(option(f[OLD_FLOATS + i], OPTIONS[i]) ?: return null)
        }
        return runCatching {
            LightingControls(
                ka = f[0], kd = f[1], ks = f[2], shininess = f[3], kq = f[4], intensity = f[5],
                ambientOn = f[6] == 1f, diffuseOn = f[7] == 1f, specularOn = f[8] == 1f, attenuationOn = f[9] == 1f,
                lightColor = Vector3f(f[10], f[11], f[12]),
                surfaceColor = if (f[13] == 1f) Vector3f(f[14], f[15], f[16]) else null,
                ambientFollowsLight = f[17] == 1f,
                options = options
            )
        }.getOrNull()
    }

    /** The value of [option] whose index [x] is exactly, or null. */
    private fun option(x: Float, option: ModelOption<*>): ShaderOption? =
        x.toInt().takeIf { it.toFloat() == x && it in option.values.indices }?.let { option.values[it] }
}
