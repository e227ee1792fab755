<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>QWidget</name>
    <message>
        <location filename="../../ui/results_window.cpp" line="54"/>
        <source>No wire snapshots in this result (snapshot rate 0).</source>
        <translation>Este resultado no tiene instantáneas de los hilos (frecuencia 0).</translation>
    </message>
</context>
<context>
    <name>catenaria::ui::CaseEditor</name>
    <message>
        <location filename="../../ui/case_editor.cpp" line="62"/>
        <source>General</source>
        <translation>General</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="63"/>
        <source>Line</source>
        <translation>Línea</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="64"/>
        <source>Pantographs</source>
        <translation>Pantógrafos</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="65"/>
        <source>Operation</source>
        <translation>Explotación</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="66"/>
        <source>Solver</source>
        <translation>Cálculo</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="67"/>
        <source>Evaluation</source>
        <translation>Evaluación</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="84"/>
        <source>A description good enough to find this calculation again.</source>
        <translation>Una descripción que permita volver a encontrar este cálculo.</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="85"/>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="86"/>
        <source>Description</source>
        <translation>Descripción</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="108"/>
        <source>Catenary</source>
        <translation>Catenaria</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="109"/>
        <source>Contact wire tension</source>
        <translation>Tensión del hilo de contacto</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="110"/>
        <source>Messenger wire tension</source>
        <translation>Tensión del sustentador</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="111"/>
        <source>Rayleigh α</source>
        <translation>Rayleigh α</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="112"/>
        <source>Rayleigh β</source>
        <translation>Rayleigh β</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="117"/>
        <source>length [m]</source>
        <translation>longitud [m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="117"/>
        <source>CW height [m]</source>
        <translation>altura HC [m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="117"/>
        <source>encumbrance [m]</source>
        <translation>altura de catenaria [m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="117"/>
        <source>pre-sag [m]</source>
        <translation>flecha previa [m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="118"/>
        <source>droppers: positions [m]</source>
        <translation>péndolas: posiciones [m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="118"/>
        <source>steady arm: mass [kg], stiffness [N/m]</source>
        <translation>brazo de atirantado: masa [kg], rigidez [N/m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="119"/>
        <source>messenger support [N/m]</source>
        <translation>apoyo del sustentador [N/m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="186"/>
        <location filename="../../ui/case_editor.cpp" line="467"/>
        <source>fixed</source>
        <translation>fijo</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="202"/>
        <source>pantograph</source>
        <translation>pantógrafo</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="202"/>
        <source>offset [m]</source>
        <translation>distancia [m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="202"/>
        <source>masses [kg]</source>
        <translation>masas [kg]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="203"/>
        <source>springs [N/m]</source>
        <translation>muelles [N/m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="203"/>
        <source>dampers [N·s/m]</source>
        <translation>amortiguadores [N·s/m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="204"/>
        <source>static force [N]</source>
        <translation>fuerza estática [N]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="210"/>
        <source>Use for the selected pantograph</source>
        <translation>Usar para el pantógrafo seleccionado</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="212"/>
        <source>From the catalogue:</source>
        <translation>Del catálogo:</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="229"/>
        <source>Add a pantograph like the last one</source>
        <translation>Añadir un pantógrafo como el último</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="230"/>
        <source>Remove the last pantograph</source>
        <translation>Quitar el último pantógrafo</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="292"/>
        <source>Speed</source>
        <translation>Velocidad</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="293"/>
        <source>Leading pantograph from</source>
        <translation>Pantógrafo delantero desde</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="294"/>
        <location filename="../../ui/case_editor.cpp" line="382"/>
        <source>to</source>
        <translation>hasta</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="311"/>
        <source>implicit (Newmark / HHT-α)</source>
        <translation>implícito (Newmark / HHT-α)</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="311"/>
        <source>explicit (central differences)</source>
        <translation>explícito (diferencias centrales)</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="314"/>
        <source>automatic (0.9 × stable step)</source>
        <translation>automático (0,9 × paso estable)</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="315"/>
        <source>stable step of the explicit integrator: not computed</source>
        <translation>paso estable del integrador explícito: sin calcular</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="317"/>
        <source>Compute the stable step</source>
        <translation>Calcular el paso estable</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="321"/>
        <source>penalty</source>
        <translation>penalización</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="321"/>
        <source>Lagrange multipliers</source>
        <translation>multiplicadores de Lagrange</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="326"/>
        <source>every step</source>
        <translation>cada paso</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="327"/>
        <source>Integrator</source>
        <translation>Integrador</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="328"/>
        <source>Maximum element length</source>
        <translation>Longitud máxima de elemento</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="329"/>
        <source>Time step</source>
        <translation>Paso de tiempo</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="331"/>
        <source>Contact</source>
        <translation>Contacto</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="332"/>
        <source>Penalty stiffness</source>
        <translation>Rigidez de penalización</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="333"/>
        <source>HHT α (0 = average acceleration)</source>
        <translation>HHT α (0 = aceleración media)</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="334"/>
        <source>Wire snapshots (animation)</source>
        <translation>Instantáneas de los hilos (animación)</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="335"/>
        <source>Output sampling of heights and uplifts</source>
        <translation>Muestreo de alturas y elevaciones</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="366"/>
        <source>stable step of the explicit integrator: %1 ms</source>
        <translation>paso estable del integrador explícito: %1 ms</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="381"/>
        <source>Evaluation window from</source>
        <translation>Ventana de evaluación desde</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="383"/>
        <source>Low-pass filter (4th-order Butterworth, zero phase)</source>
        <translation>Filtro paso bajo (Butterworth de 4.º orden, fase nula)</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="406"/>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="516"/>
        <source>Cannot run: %1</source>
        <translation>No se puede calcular: %1</translation>
    </message>
</context>
<context>
    <name>QWidget</name>
    <message>
        <location filename="../../ui/case_editor.cpp" line="607"/>
        <source>Elevation of the line (messenger sag schematic)</source>
        <translation>Alzado de la línea (flecha del sustentador esquemática)</translation>
    </message>
</context>
<context>
    <name>catenaria::ui::LinkageDialog</name>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="107"/>
        <source>Linkage study — the pantograph&apos;s four-bar frame</source>
        <translation>Estudio del mecanismo — el cuadrilátero articulado del pantógrafo</translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="129"/>
        <source>Working height y_D</source>
        <translation>Altura de trabajo y_D</translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="147"/>
        <source>Save the equivalent pantograph to the catalogue</source>
        <translation>Guardar el pantógrafo equivalente en el catálogo</translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="186"/>
        <source>α [deg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="187"/>
        <source>I(α) [kg] (eq. 10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="192"/>
        <source>m_D [kg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="195"/>
        <source>k_D [N/m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="198"/>
        <source>working height y_D [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="199"/>
        <source>equivalent frame mass m_D [kg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="200"/>
        <source>equivalent frame stiffness k_D [N/m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="215"/>
        <source>At %1 m (α0 = %2°): frame m_D = %3 kg on k_D = %4 N/m, static force F = %5 N; head %6 kg on %7 N/m.%8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="226"/>
        <source> k_D ≤ 0: the lumped model is unstable at this height.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="243"/>
        <source>entered in the linkage study</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="246"/>
        <source> Saved.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>QWidget</name>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="63"/>
        <source>The loop cannot close here.</source>
        <translation>El cuadrilátero no cierra aquí.</translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="98"/>
        <source>α = %1°, β = %2°, γ = %3°, y_D = %4 m</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>catenaria::ui::MainWindow</name>
    <message>
        <location filename="../../ui/main_window.cpp" line="81"/>
        <source>Catenaria — pantograph–catenary interaction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="93"/>
        <source>Run</source>
        <translation>Calcular</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="95"/>
        <location filename="../../ui/main_window.cpp" line="554"/>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="101"/>
        <source>ready</source>
        <translation>listo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="125"/>
        <source>x = %1 m — %2 % — about %3 s left</source>
        <translation>x = %1 m — %2 % — quedan unos %3 s</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="136"/>
        <source>done in %1 s</source>
        <translation>hecho en %1 s</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="145"/>
        <source>Run finished: Fm %1 N, σ %2 N.</source>
        <translation>Cálculo terminado: Fm %1 N, σ %2 N.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="153"/>
        <source>cancelled</source>
        <translation>cancelado</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="154"/>
        <source>Run cancelled; the case and the catalogue are as they were.</source>
        <translation>Cálculo cancelado; el caso y el catálogo siguen como estaban.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="160"/>
        <source>failed</source>
        <translation>fallido</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="161"/>
        <source>The run failed: %1</source>
        <translation>El cálculo falló: %1</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="178"/>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="179"/>
        <source>&amp;New case</source>
        <translation>&amp;Nuevo caso</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="180"/>
        <source>&amp;Open case…</source>
        <translation>&amp;Abrir caso…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="182"/>
        <source>&amp;Save</source>
        <translation>&amp;Guardar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="183"/>
        <source>Save &amp;as…</source>
        <translation>Guardar &amp;como…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="185"/>
        <source>&amp;Recent cases</source>
        <translation>Casos &amp;recientes</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="187"/>
        <source>&amp;Import case…</source>
        <translation>&amp;Importar caso…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="188"/>
        <source>&amp;Export case…</source>
        <translation>&amp;Exportar caso…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="189"/>
        <source>Export &amp;report…</source>
        <translation>Exportar &amp;informe…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="190"/>
        <source>Export &amp;video…</source>
        <translation>Exportar &amp;vídeo…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="192"/>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="194"/>
        <source>&amp;Edit</source>
        <translation>&amp;Edición</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="195"/>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="197"/>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="208"/>
        <source>Cu&amp;t</source>
        <translation>Cor&amp;tar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="209"/>
        <source>&amp;Copy</source>
        <translation>&amp;Copiar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="210"/>
        <source>&amp;Paste</source>
        <translation>&amp;Pegar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="211"/>
        <source>&amp;Catalogue</source>
        <translation>&amp;Catálogo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="214"/>
        <source>&amp;Reports</source>
        <translation>&amp;Informes</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="215"/>
        <source>Catalogue listing (PDF)…</source>
        <translation>Listado del catálogo (PDF)…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="217"/>
        <source>Catalogue listing</source>
        <translation>Listado del catálogo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="223"/>
        <location filename="../../ui/main_window.cpp" line="544"/>
        <source>Wrote %1 (%2 pages).</source>
        <translation>Escrito %1 (%2 páginas).</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="226"/>
        <source>&amp;Tools</source>
        <translation>&amp;Utilidades</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="227"/>
        <source>&amp;Linkage study…</source>
        <translation>Estudio del &amp;mecanismo…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="231"/>
        <source>&amp;Check the catalogue</source>
        <translation>&amp;Comprobar el catálogo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="232"/>
        <source>&amp;Back up the catalogue…</source>
        <translation>Copia de &amp;seguridad del catálogo…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="233"/>
        <source>C&amp;ompact the catalogue</source>
        <translation>C&amp;ompactar el catálogo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="234"/>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="235"/>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="240"/>
        <source>The language changes when Catenaria starts again.</source>
        <translation>El idioma cambia al volver a abrir Catenaria.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="242"/>
        <source>&amp;About Catenaria</source>
        <translation>&amp;Acerca de Catenaria</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="243"/>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="283"/>
        <source>Opened %1; last result: Fm %2 N.</source>
        <translation>Abierto %1; último resultado: Fm %2 N.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="293"/>
        <source>Opened %1.</source>
        <translation>Abierto %1.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="307"/>
        <source>Saved %1.</source>
        <translation>Guardado %1.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="314"/>
        <source>Save as</source>
        <translation>Guardar como</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="314"/>
        <source>Name of the new case</source>
        <translation>Nombre del caso nuevo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="315"/>
        <source> (variant)</source>
        <translation> (variante)</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="338"/>
        <source>Cannot run: %1</source>
        <translation>No se puede calcular: %1</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="344"/>
        <source>starting…</source>
        <translation>empezando…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="359"/>
        <source>Open a case</source>
        <translation>Abrir un caso</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="363"/>
        <source>Filter by name or description…</source>
        <translation>Filtrar por nombre o descripción…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="367"/>
        <source>name</source>
        <translation>nombre</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="367"/>
        <source>description</source>
        <translation>descripción</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="367"/>
        <source>modified</source>
        <translation>modificado</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="367"/>
        <source>last result</source>
        <translation>último resultado</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="387"/>
        <source>Duplicate as a variant</source>
        <translation>Duplicar como variante</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="415"/>
        <source>Catalogue — %1</source>
        <translation>Catálogo — %1</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="482"/>
        <source>New row</source>
        <translation>Fila nueva</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="483"/>
        <source>Delete the selected row</source>
        <translation>Borrar la fila seleccionada</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="492"/>
        <source>Not saved: %1</source>
        <translation>No guardado: %1</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="514"/>
        <source>Import case</source>
        <translation>Importar caso</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="514"/>
        <source>Case files (*.json)</source>
        <translation>Ficheros de caso (*.json)</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="519"/>
        <source>Import</source>
        <translation>Importar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="530"/>
        <source>Export case</source>
        <translation>Exportar caso</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="538"/>
        <source>Run the case first: the report describes a result.</source>
        <translation>Calcule antes el caso: el informe describe un resultado.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="539"/>
        <source>Export report</source>
        <translation>Exportar informe</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="550"/>
        <source>Run the case first: the video shows a result.</source>
        <translation>Calcule antes el caso: el vídeo muestra un resultado.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="551"/>
        <source>Export video</source>
        <translation>Exportar vídeo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="554"/>
        <source>Encoding the video…</source>
        <translation>Codificando el vídeo…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="564"/>
        <source>Wrote %1 (%2 frames).</source>
        <translation>Escrito %1 (%2 fotogramas).</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="570"/>
        <source>The catalogue is sound.</source>
        <translation>El catálogo está bien.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="579"/>
        <source>Back up the catalogue</source>
        <translation>Copia de seguridad del catálogo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="585"/>
        <source>Backed up to %1.</source>
        <translation>Copia en %1.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="592"/>
        <source>The catalogue is compacted.</source>
        <translation>El catálogo está compactado.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="597"/>
        <source>About Catenaria</source>
        <translation>Acerca de Catenaria</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="598"/>
        <source>&lt;b&gt;Catenaria&lt;/b&gt; %1&lt;br&gt;Pantograph–catenary dynamic interaction, after the INDICA tool (Benet et al.). Catalogue: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="601"/>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="608"/>
        <source>Catenaria — %1[*]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="633"/>
        <source>Unsaved changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="634"/>
        <source>The case %1 has unsaved changes. Save them?</source>
        <translation>El caso %1 tiene cambios sin guardar. ¿Guardarlos?</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../../ui/animation_frame.cpp" line="140"/>
        <source>%1   t = %2 s   x = %3 m   vertical exaggeration × %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/animation_frame.cpp" line="185"/>
        <source>contact force of pantograph 1, filtered [N] along the line</source>
        <translation>fuerza de contacto del pantógrafo 1, filtrada [N] a lo largo de la línea</translation>
    </message>
    <message>
        <location filename="../../ui/catalogue_report_pdf.cpp" line="20"/>
        <source>Catenaria catalogue listing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/catalogue_report_pdf.cpp" line="24"/>
        <location filename="../../ui/report_pdf.cpp" line="116"/>
        <source>%1: the report cannot be written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/catalogue_report_pdf.cpp" line="38"/>
        <source>Catalogue %1 — %2 — Catenaria %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/catalogue_report_pdf.cpp" line="49"/>
        <source>%1 (%2 rows)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="91"/>
        <source>Efforts — contact force along the line</source>
        <translation>Esfuerzos — fuerza de contacto a lo largo de la línea</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="92"/>
        <location filename="../../ui/diagrams.cpp" line="127"/>
        <source>position of the pantograph [m]</source>
        <translation>posición del pantógrafo [m]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="92"/>
        <source>contact force [N]</source>
        <translation>fuerza de contacto [N]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="102"/>
        <source>pantograph %1 raw</source>
        <translation>pantógrafo %1 sin filtrar</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="107"/>
        <source>pantograph %1, 0–%2 Hz</source>
        <translation>pantógrafo %1, 0–%2 Hz</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="114"/>
        <source>pantograph %1, wire %2</source>
        <translation>pantógrafo %1, hilo %2</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="126"/>
        <source>Elevation — contact point height</source>
        <translation>Elevación — altura del punto de contacto</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="127"/>
        <source>height [m]</source>
        <translation>altura [m]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="132"/>
        <source>static contact wire %1</source>
        <translation>hilo de contacto %1 en reposo</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="142"/>
        <source>contact point, pantograph %1</source>
        <translation>punto de contacto, pantógrafo %1</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="150"/>
        <source>Distribution of forces in the evaluation window</source>
        <translation>Distribución de fuerzas en la ventana de evaluación</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="151"/>
        <location filename="../../ui/diagrams.cpp" line="211"/>
        <source>contact force, filtered [N]</source>
        <translation>fuerza de contacto filtrada [N]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="151"/>
        <source>probability density [1/N]</source>
        <translation>densidad de probabilidad [1/N]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="177"/>
        <source>pantograph 1, %1 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="190"/>
        <source>normal fit: Fm %1 N, σ %2 N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="198"/>
        <source>Fm − 3σ = %1 N   Fm = %2 N   Fm + 3σ = %3 N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="209"/>
        <location filename="../../ui/diagrams.cpp" line="338"/>
        <source>Effort / elevation</source>
        <translation>Esfuerzo / elevación</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="210"/>
        <source>contact point above its static height [mm]</source>
        <translation>punto de contacto sobre su altura estática [mm]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="228"/>
        <source>pantograph %1</source>
        <translation>pantógrafo %1</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="255"/>
        <location filename="../../ui/diagrams.cpp" line="340"/>
        <source>Position / time</source>
        <translation>Posición / tiempo</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="255"/>
        <location filename="../../ui/diagrams.cpp" line="301"/>
        <source>time [s]</source>
        <translation>tiempo [s]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="256"/>
        <source>height above the datum [mm]</source>
        <translation>altura sobre la referencia [mm]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="270"/>
        <source>pantograph %1 head</source>
        <translation>pantógrafo %1, cabeza</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="271"/>
        <source>pantograph %1 mass %2</source>
        <translation>pantógrafo %1, masa %2</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="290"/>
        <source>contact wire at support x = %1 m</source>
        <translation>hilo de contacto en el apoyo x = %1 m</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="300"/>
        <source>position along the line [m]</source>
        <translation>posición a lo largo de la línea [m]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="315"/>
        <source>uplift [mm]</source>
        <translation>elevación [mm]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="332"/>
        <source>Efforts</source>
        <translation>Esfuerzos</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="334"/>
        <source>Elevation</source>
        <translation>Elevación</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="336"/>
        <source>Distribution of forces</source>
        <translation>Distribución de fuerzas</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="405"/>
        <source>%1: the diagram cannot be written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="57"/>
        <source>edit</source>
        <translation>edición</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="111"/>
        <source>Catenaria calculation report: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="125"/>
        <source>Calculation report</source>
        <translation>Informe de cálculo</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="134"/>
        <source>Pantograph–catenary dynamic interaction
%1 km/h, %2 pantograph(s)

Date: %3
Software: Catenaria %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="143"/>
        <source>1. Inputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="147"/>
        <source>Catenary %1: %2. Contact wire %3 (%4 kg/m, EI %5 N·m²) at %6 kN; messenger %7 (%8 kg/m, EI %9 N·m²) at %10 kN; Rayleigh α %11 1/s, β %12 s; ends %13.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="162"/>
        <location filename="../../ui/report_pdf.cpp" line="180"/>
        <source>fixed</source>
        <translation>fijo</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="162"/>
        <source>anchored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="178"/>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="183"/>
        <location filename="../../ui/report_pdf.cpp" line="251"/>
        <source>span</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="183"/>
        <source>start x [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="183"/>
        <source>length [m]</source>
        <translation>longitud [m]</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="184"/>
        <source>CW height [m]</source>
        <translation>altura HC [m]</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="184"/>
        <source>encumbrance [m]</source>
        <translation>altura de catenaria [m]</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="185"/>
        <source>pre-sag [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="185"/>
        <source>droppers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="185"/>
        <source>steady arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="186"/>
        <source>messenger support</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="203"/>
        <source>#</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="203"/>
        <source>pantograph</source>
        <translation>pantógrafo</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="203"/>
        <source>offset [m]</source>
        <translation>distancia [m]</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="204"/>
        <source>masses [kg]</source>
        <translation>masas [kg]</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="204"/>
        <source>springs [N/m]</source>
        <translation>muelles [N/m]</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="205"/>
        <source>dampers [N·s/m]</source>
        <translation>amortiguadores [N·s/m]</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="205"/>
        <source>F0 [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="205"/>
        <source>contacts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="208"/>
        <source>Operation: %1 km/h from x = %2 m to %3 m. Solver: %4, element ≤ %5 m, time step %6 ms, contact %7%8. Evaluation window %9–%10 m, filter 0–%11 Hz (4th-order Butterworth, zero phase).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="218"/>
        <source>penalty</source>
        <translation>penalización</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="219"/>
        <source>Lagrange multipliers</source>
        <translation>multiplicadores de Lagrange</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="229"/>
        <source>2. Static results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="234"/>
        <source>Catenary %1: %2 DOFs; largest difference between designed and solved contact-wire height at the droppers %3 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="251"/>
        <source>dropper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="251"/>
        <source>x [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="252"/>
        <source>unstretched length [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="252"/>
        <source>static length [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="253"/>
        <source>preload [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="264"/>
        <source>position [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="265"/>
        <source>elasticity [mm/N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="269"/>
        <source>Elasticity of the contact wire, span %1 (small force): support %2, mid-span %3, max %4, min %5 mm/N, non-uniformity %6 %.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="287"/>
        <source>%1. %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="296"/>
        <source>%1. Statistics and checks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="301"/>
        <source>Pantograph %1, contact force filtered 0–%2 Hz in the window (%3 samples):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="308"/>
        <source>EN 50367 target for AC lines 0.00097·v² + 70 = %1 N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="309"/>
        <source>below target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="309"/>
        <source>above target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="311"/>
        <source>EN 50367: σ ≤ 0.3·Fm = %1 N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="312"/>
        <location filename="../../ui/report_pdf.cpp" line="315"/>
        <source>pass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="312"/>
        <location filename="../../ui/report_pdf.cpp" line="315"/>
        <source>fail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="314"/>
        <source>EN 50367: Fm − 3σ &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="316"/>
        <source>max [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="317"/>
        <source>min [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="318"/>
        <source>loss of contact [%]</source>
        <translation>pérdida de contacto [%]</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="319"/>
        <source>largest uplift at the evaluated supports [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="321"/>
        <source>quantity</source>
        <translation>magnitud</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="321"/>
        <source>value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="321"/>
        <source>criterion</source>
        <translation>criterio</translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="322"/>
        <source>verdict</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="329"/>
        <source>This is the EN 50318:2002 reference case: `catenaria-cli validate en50318-2002` prints every quantity against the standard&apos;s accepted ranges.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="332"/>
        <source>EN 50318:2002 ranges apply to its reference case only; the values above are reported as measured.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="335"/>
        <source>%1. Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/report_pdf.cpp" line="336"/>
        <source>%1 DOFs, %2 steps of %3 ms, %4 s simulated in %5 s of solver time (statics %6 s); at most %7 droppers slack at once.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/video_encoder.cpp" line="43"/>
        <source>video: the encoder refused a frame.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/video_encoder.cpp" line="52"/>
        <source>video: encoding failed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/video_encoder.cpp" line="61"/>
        <source>video: the file cannot be written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/video_encoder.cpp" line="76"/>
        <source>video: the size must be positive even numbers and the rate positive.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/video_encoder.cpp" line="82"/>
        <source>video: cannot create an MP4 container.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/video_encoder.cpp" line="91"/>
        <source>video: neither H.264 (libx264) nor MPEG-4 encoders are available.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/video_encoder.cpp" line="114"/>
        <source>video: the %1 encoder cannot be opened.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/video_encoder.cpp" line="120"/>
        <source>video: %1 cannot be written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/video_encoder.cpp" line="125"/>
        <source>video: the MP4 header cannot be written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/video_encoder.cpp" line="145"/>
        <source>video: the encoder is not open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/video_encoder.cpp" line="168"/>
        <source>video: the MP4 trailer cannot be written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/video_export.cpp" line="18"/>
        <source>video: the run stored no wire snapshots (snapshot rate 0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/video_export.cpp" line="60"/>
        <source>video: cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>catenaria::ui::ResultsWindow</name>
    <message>
        <location filename="../../ui/results_window.cpp" line="61"/>
        <source>Results</source>
        <translation>Resultados</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="73"/>
        <source>Statistics</source>
        <translation>Estadísticas</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="79"/>
        <location filename="../../ui/results_window.cpp" line="111"/>
        <source>Play</source>
        <translation>Reproducir</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="87"/>
        <source>vertical exaggeration × </source>
        <translation>exageración vertical × </translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="92"/>
        <source>Animation</source>
        <translation>Animación</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="96"/>
        <source>Export %1…</source>
        <translation>Exportar %1…</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="111"/>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="124"/>
        <source>Results — %1</source>
        <translation>Resultados — %1</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="149"/>
        <source>quantity</source>
        <translation>magnitud</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="151"/>
        <source>pantograph %1</source>
        <translation>pantógrafo %1</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="152"/>
        <source>criterion</source>
        <translation>criterio</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="161"/>
        <source>Fm [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="162"/>
        <source>EN 50367 target (AC) %1 N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="163"/>
        <source>σ [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="163"/>
        <source>EN 50367: ≤ 0.3·Fm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="164"/>
        <source>Fm + 3σ [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="165"/>
        <source>Fm − 3σ [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="165"/>
        <source>EN 50367: &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="166"/>
        <source>max [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="167"/>
        <source>min [N]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="168"/>
        <source>loss of contact [%]</source>
        <translation>pérdida de contacto [%]</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="180"/>
        <source>uplift at the evaluated supports [mm]</source>
        <translation>elevación en los apoyos evaluados [mm]</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="192"/>
        <source>Export diagram</source>
        <translation>Exportar diagrama</translation>
    </message>
</context>
</TS>
