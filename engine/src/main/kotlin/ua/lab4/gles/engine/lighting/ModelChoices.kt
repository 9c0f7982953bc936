package ua.lab4.gles.engine.lighting

/**
 * One value of each [ModelOption] (an immutable value: equal choices are equal): what [LightingControls] and
 * [LightingVariant] hold, every option at its default unless set ([with]).
 */
public class ModelChoices private constructor(private val picked: List<ShaderOption>) {
    /** The value of [option]. */
    @Suppress("UNCHECKED_CAST")
    public operator fun <T : ShaderOption> get(option: ModelOption<T>): T = picked[ModelOption.ALL.indexOf(option)] as T

    /** These choices with [value] for its option. */
    public fun with(value: ShaderOption): ModelChoices {
        val at = ModelOption.ALL.indexOf(ModelOption.of(value))
        return ModelChoices(picked.mapIndexed { i, v -> if (i == at) value else v })
    }

    /** Every value, in [ModelOption.ALL]'s order. */
    public val values: List<ShaderOption> get() = picked

    /** Each option's value mapped by [f] (e.g. [ModelOption.drawn]), as choices. */
    public fun map(f: (ModelOption<*>, ShaderOption) -> ShaderOption): ModelChoices =
        ModelChoices(ModelOption.ALL.mapIndexed { i, o -> f(o, picked[i]) })

    override fun equals(other: Any?): Boolean = other is ModelChoices && other.picked == picked

    override fun hashCode(): Int = picked.hashCode()

    override fun toString(): String = picked.joinToString(", ", "ModelChoices(", ")")

    public companion object {
        /** Every option at the assignment's choice. */
        public val DEFAULT: ModelChoices = ModelChoices(ModelOption.ALL.map { it.values[0] })

        /** [DEFAULT] with each of [values] set. */
        public fun of(vararg values: ShaderOption): ModelChoices = values.fold(DEFAULT) { c, v -> c.with(v) }
    }
}
