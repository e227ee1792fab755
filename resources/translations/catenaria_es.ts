<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>QWidget</name>
    <message>
        <location filename="../../ui/results_window.cpp" line="54"/>
        <source>No wire snapshots in this result (snapshot rate 0).</source>
        <translation type="unfinished">Este resultado no tiene instantáneas de los hilos (frecuencia 0).</translation>
    </message>
</context>
<context>
    <name>catenaria::ui::CaseEditor</name>
    <message>
        <location filename="../../ui/case_editor.cpp" line="61"/>
        <source>General</source>
        <translation type="unfinished">General</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="62"/>
        <source>Line</source>
        <translation type="unfinished">Línea</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="63"/>
        <source>Pantographs</source>
        <translation type="unfinished">Pantógrafos</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="64"/>
        <source>Operation</source>
        <translation type="unfinished">Explotación</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="65"/>
        <source>Solver</source>
        <translation type="unfinished">Cálculo</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="66"/>
        <source>Evaluation</source>
        <translation type="unfinished">Evaluación</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="83"/>
        <source>A description good enough to find this calculation again.</source>
        <translation type="unfinished">Una descripción que permita volver a encontrar este cálculo.</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="84"/>
        <source>Name</source>
        <translation type="unfinished">Nombre</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="85"/>
        <source>Description</source>
        <translation type="unfinished">Descripción</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="107"/>
        <source>Catenary</source>
        <translation type="unfinished">Catenaria</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="108"/>
        <source>Contact wire tension</source>
        <translation type="unfinished">Tensión del hilo de contacto</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="109"/>
        <source>Messenger wire tension</source>
        <translation type="unfinished">Tensión del sustentador</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="110"/>
        <source>Rayleigh α</source>
        <translation type="unfinished">Rayleigh α</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="111"/>
        <source>Rayleigh β</source>
        <translation type="unfinished">Rayleigh β</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="116"/>
        <source>length [m]</source>
        <translation type="unfinished">longitud [m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="116"/>
        <source>CW height [m]</source>
        <translation type="unfinished">altura HC [m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="116"/>
        <source>encumbrance [m]</source>
        <translation type="unfinished">altura de catenaria [m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="116"/>
        <source>pre-sag [m]</source>
        <translation type="unfinished">flecha previa [m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="117"/>
        <source>droppers: positions [m]</source>
        <translation type="unfinished">péndolas: posiciones [m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="117"/>
        <source>steady arm: mass [kg], stiffness [N/m]</source>
        <translation type="unfinished">brazo de atirantado: masa [kg], rigidez [N/m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="118"/>
        <source>messenger support [N/m]</source>
        <translation type="unfinished">apoyo del sustentador [N/m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="185"/>
        <location filename="../../ui/case_editor.cpp" line="462"/>
        <source>fixed</source>
        <translation type="unfinished">fijo</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="201"/>
        <source>pantograph</source>
        <translation type="unfinished">pantógrafo</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="201"/>
        <source>offset [m]</source>
        <translation type="unfinished">distancia [m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="201"/>
        <source>masses [kg]</source>
        <translation type="unfinished">masas [kg]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="202"/>
        <source>springs [N/m]</source>
        <translation type="unfinished">muelles [N/m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="202"/>
        <source>dampers [N·s/m]</source>
        <translation type="unfinished">amortiguadores [N·s/m]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="203"/>
        <source>static force [N]</source>
        <translation type="unfinished">fuerza estática [N]</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="209"/>
        <source>Use for the selected pantograph</source>
        <translation type="unfinished">Usar para el pantógrafo seleccionado</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="211"/>
        <source>From the catalogue:</source>
        <translation type="unfinished">Del catálogo:</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="225"/>
        <source>Add a pantograph like the last one</source>
        <translation type="unfinished">Añadir un pantógrafo como el último</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="226"/>
        <source>Remove the last pantograph</source>
        <translation type="unfinished">Quitar el último pantógrafo</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="288"/>
        <source>Speed</source>
        <translation type="unfinished">Velocidad</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="289"/>
        <source>Leading pantograph from</source>
        <translation type="unfinished">Pantógrafo delantero desde</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="290"/>
        <location filename="../../ui/case_editor.cpp" line="377"/>
        <source>to</source>
        <translation type="unfinished">hasta</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="307"/>
        <source>implicit (Newmark / HHT-α)</source>
        <translation type="unfinished">implícito (Newmark / HHT-α)</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="307"/>
        <source>explicit (central differences)</source>
        <translation type="unfinished">explícito (diferencias centrales)</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="310"/>
        <source>automatic (0.9 × stable step)</source>
        <translation type="unfinished">automático (0,9 × paso estable)</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="311"/>
        <source>stable step of the explicit integrator: not computed</source>
        <translation type="unfinished">paso estable del integrador explícito: sin calcular</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="313"/>
        <source>Compute the stable step</source>
        <translation type="unfinished">Calcular el paso estable</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="317"/>
        <source>penalty</source>
        <translation type="unfinished">penalización</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="317"/>
        <source>Lagrange multipliers</source>
        <translation type="unfinished">multiplicadores de Lagrange</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="322"/>
        <source>every step</source>
        <translation type="unfinished">cada paso</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="323"/>
        <source>Integrator</source>
        <translation type="unfinished">Integrador</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="324"/>
        <source>Maximum element length</source>
        <translation type="unfinished">Longitud máxima de elemento</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="325"/>
        <source>Time step</source>
        <translation type="unfinished">Paso de tiempo</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="327"/>
        <source>Contact</source>
        <translation type="unfinished">Contacto</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="328"/>
        <source>Penalty stiffness</source>
        <translation type="unfinished">Rigidez de penalización</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="329"/>
        <source>HHT α (0 = average acceleration)</source>
        <translation type="unfinished">HHT α (0 = aceleración media)</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="330"/>
        <source>Wire snapshots (animation)</source>
        <translation type="unfinished">Instantáneas de los hilos (animación)</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="331"/>
        <source>Output sampling of heights and uplifts</source>
        <translation type="unfinished">Muestreo de alturas y elevaciones</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="361"/>
        <source>stable step of the explicit integrator: %1 ms</source>
        <translation type="unfinished">paso estable del integrador explícito: %1 ms</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="376"/>
        <source>Evaluation window from</source>
        <translation type="unfinished">Ventana de evaluación desde</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="378"/>
        <source>Low-pass filter (4th-order Butterworth, zero phase)</source>
        <translation type="unfinished">Filtro paso bajo (Butterworth de 4.º orden, fase nula)</translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="401"/>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/case_editor.cpp" line="511"/>
        <source>Cannot run: %1</source>
        <translation type="unfinished">No se puede calcular: %1</translation>
    </message>
</context>
<context>
    <name>QWidget</name>
    <message>
        <location filename="../../ui/case_editor.cpp" line="578"/>
        <source>Elevation of the line (messenger sag schematic)</source>
        <translation type="unfinished">Alzado de la línea (flecha del sustentador esquemática)</translation>
    </message>
</context>
<context>
    <name>catenaria::ui::LinkageDialog</name>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="107"/>
        <source>Linkage study — the pantograph&apos;s four-bar frame</source>
        <translation type="unfinished">Estudio del mecanismo — el cuadrilátero articulado del pantógrafo</translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="129"/>
        <source>Working height y_D</source>
        <translation type="unfinished">Altura de trabajo y_D</translation>
    </message>
    <message>
        <location filename="../../ui/linkage_dialog.cpp" line="147"/>
        <source>Save the equivalent pantograph to the catalogue</source>
        <translation type="unfinished">Guardar el pantógrafo equivalente en el catálogo</translation>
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
        <translation type="unfinished">El cuadrilátero no cierra aquí.</translation>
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
        <location filename="../../ui/main_window.cpp" line="76"/>
        <source>Catenaria — pantograph–catenary interaction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="88"/>
        <source>Run</source>
        <translation type="unfinished">Calcular</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="90"/>
        <location filename="../../ui/main_window.cpp" line="490"/>
        <source>Cancel</source>
        <translation type="unfinished">Cancelar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="96"/>
        <source>ready</source>
        <translation type="unfinished">listo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="120"/>
        <source>x = %1 m — %2 % — about %3 s left</source>
        <translation type="unfinished">x = %1 m — %2 % — quedan unos %3 s</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="131"/>
        <source>done in %1 s</source>
        <translation type="unfinished">hecho en %1 s</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="140"/>
        <source>Run finished: Fm %1 N, σ %2 N.</source>
        <translation type="unfinished">Cálculo terminado: Fm %1 N, σ %2 N.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="148"/>
        <source>cancelled</source>
        <translation type="unfinished">cancelado</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="149"/>
        <source>Run cancelled; the case and the catalogue are as they were.</source>
        <translation type="unfinished">Cálculo cancelado; el caso y el catálogo siguen como estaban.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="155"/>
        <source>failed</source>
        <translation type="unfinished">fallido</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="156"/>
        <source>The run failed: %1</source>
        <translation type="unfinished">El cálculo falló: %1</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="173"/>
        <source>&amp;File</source>
        <translation type="unfinished">&amp;Archivo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="174"/>
        <source>&amp;New case</source>
        <translation type="unfinished">&amp;Nuevo caso</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="175"/>
        <source>&amp;Open case…</source>
        <translation type="unfinished">&amp;Abrir caso…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="177"/>
        <source>&amp;Save</source>
        <translation type="unfinished">&amp;Guardar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="178"/>
        <source>Save &amp;as…</source>
        <translation type="unfinished">Guardar &amp;como…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="180"/>
        <source>&amp;Recent cases</source>
        <translation type="unfinished">Casos &amp;recientes</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="182"/>
        <source>&amp;Import case…</source>
        <translation type="unfinished">&amp;Importar caso…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="183"/>
        <source>&amp;Export case…</source>
        <translation type="unfinished">&amp;Exportar caso…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="184"/>
        <source>Export &amp;report…</source>
        <translation type="unfinished">Exportar &amp;informe…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="185"/>
        <source>Export &amp;video…</source>
        <translation type="unfinished">Exportar &amp;vídeo…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="187"/>
        <source>&amp;Quit</source>
        <translation type="unfinished">&amp;Salir</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="189"/>
        <source>&amp;Edit</source>
        <translation type="unfinished">&amp;Edición</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="190"/>
        <source>&amp;Undo</source>
        <translation type="unfinished">&amp;Deshacer</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="192"/>
        <source>&amp;Redo</source>
        <translation type="unfinished">&amp;Rehacer</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="203"/>
        <source>Cu&amp;t</source>
        <translation type="unfinished">Cor&amp;tar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="204"/>
        <source>&amp;Copy</source>
        <translation type="unfinished">&amp;Copiar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="205"/>
        <source>&amp;Paste</source>
        <translation type="unfinished">&amp;Pegar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="206"/>
        <source>&amp;Catalogue</source>
        <translation type="unfinished">&amp;Catálogo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="209"/>
        <source>&amp;Reports</source>
        <translation type="unfinished">&amp;Informes</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="210"/>
        <source>Catalogue listing (PDF)…</source>
        <translation type="unfinished">Listado del catálogo (PDF)…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="212"/>
        <source>Catalogue listing</source>
        <translation type="unfinished">Listado del catálogo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="218"/>
        <location filename="../../ui/main_window.cpp" line="480"/>
        <source>Wrote %1 (%2 pages).</source>
        <translation type="unfinished">Escrito %1 (%2 páginas).</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="221"/>
        <source>&amp;Tools</source>
        <translation type="unfinished">&amp;Utilidades</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="222"/>
        <source>&amp;Linkage study…</source>
        <translation type="unfinished">Estudio del &amp;mecanismo…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="226"/>
        <source>&amp;Check the catalogue</source>
        <translation type="unfinished">&amp;Comprobar el catálogo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="227"/>
        <source>&amp;Back up the catalogue…</source>
        <translation type="unfinished">Copia de &amp;seguridad del catálogo…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="228"/>
        <source>C&amp;ompact the catalogue</source>
        <translation type="unfinished">C&amp;ompactar el catálogo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="229"/>
        <source>&amp;Help</source>
        <translation type="unfinished">A&amp;yuda</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="230"/>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="234"/>
        <source>The language changes when Catenaria starts again.</source>
        <translation>El idioma cambia al volver a abrir Catenaria.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="236"/>
        <source>&amp;About Catenaria</source>
        <translation type="unfinished">&amp;Acerca de Catenaria</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="237"/>
        <source>Main</source>
        <translation type="unfinished">Principal</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="267"/>
        <source>Opened %1; last result: Fm %2 N.</source>
        <translation type="unfinished">Abierto %1; último resultado: Fm %2 N.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="277"/>
        <source>Opened %1.</source>
        <translation type="unfinished">Abierto %1.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="291"/>
        <source>Saved %1.</source>
        <translation type="unfinished">Guardado %1.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="298"/>
        <source>Save as</source>
        <translation type="unfinished">Guardar como</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="298"/>
        <source>Name of the new case</source>
        <translation type="unfinished">Nombre del caso nuevo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="299"/>
        <source> (variant)</source>
        <translation type="unfinished"> (variante)</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="322"/>
        <source>Cannot run: %1</source>
        <translation type="unfinished">No se puede calcular: %1</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="328"/>
        <source>starting…</source>
        <translation type="unfinished">empezando…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="343"/>
        <source>Open a case</source>
        <translation type="unfinished">Abrir un caso</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="347"/>
        <source>Filter by name or description…</source>
        <translation type="unfinished">Filtrar por nombre o descripción…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="351"/>
        <source>name</source>
        <translation type="unfinished">nombre</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="351"/>
        <source>description</source>
        <translation type="unfinished">descripción</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="351"/>
        <source>modified</source>
        <translation type="unfinished">modificado</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="351"/>
        <source>last result</source>
        <translation type="unfinished">último resultado</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="371"/>
        <source>Duplicate as a variant</source>
        <translation type="unfinished">Duplicar como variante</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="392"/>
        <source>Catalogue — %1</source>
        <translation type="unfinished">Catálogo — %1</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="423"/>
        <source>New row</source>
        <translation type="unfinished">Fila nueva</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="424"/>
        <source>Delete the selected row</source>
        <translation type="unfinished">Borrar la fila seleccionada</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="431"/>
        <source>Not saved: %1</source>
        <translation type="unfinished">No guardado: %1</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="450"/>
        <source>Import case</source>
        <translation type="unfinished">Importar caso</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="450"/>
        <source>Case files (*.json)</source>
        <translation type="unfinished">Ficheros de caso (*.json)</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="455"/>
        <source>Import</source>
        <translation type="unfinished">Importar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="466"/>
        <source>Export case</source>
        <translation type="unfinished">Exportar caso</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="474"/>
        <source>Run the case first: the report describes a result.</source>
        <translation type="unfinished">Calcule antes el caso: el informe describe un resultado.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="475"/>
        <source>Export report</source>
        <translation type="unfinished">Exportar informe</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="486"/>
        <source>Run the case first: the video shows a result.</source>
        <translation type="unfinished">Calcule antes el caso: el vídeo muestra un resultado.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="487"/>
        <source>Export video</source>
        <translation type="unfinished">Exportar vídeo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="490"/>
        <source>Encoding the video…</source>
        <translation type="unfinished">Codificando el vídeo…</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="500"/>
        <source>Wrote %1 (%2 frames).</source>
        <translation type="unfinished">Escrito %1 (%2 fotogramas).</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="506"/>
        <source>The catalogue is sound.</source>
        <translation type="unfinished">El catálogo está bien.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="515"/>
        <source>Back up the catalogue</source>
        <translation type="unfinished">Copia de seguridad del catálogo</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="521"/>
        <source>Backed up to %1.</source>
        <translation type="unfinished">Copia en %1.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="528"/>
        <source>The catalogue is compacted.</source>
        <translation type="unfinished">El catálogo está compactado.</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="533"/>
        <source>About Catenaria</source>
        <translation type="unfinished">Acerca de Catenaria</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="534"/>
        <source>&lt;b&gt;Catenaria&lt;/b&gt; %1&lt;br&gt;Pantograph–catenary dynamic interaction, after the INDICA tool (Benet et al.). Catalogue: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="537"/>
        <source>none</source>
        <translation type="unfinished">ninguno</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="544"/>
        <source>Catenaria — %1[*]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="569"/>
        <source>Unsaved changes</source>
        <translation type="unfinished">Cambios sin guardar</translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="570"/>
        <source>The case %1 has unsaved changes. Save them?</source>
        <translation type="unfinished">El caso %1 tiene cambios sin guardar. ¿Guardarlos?</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../../ui/animation_frame.cpp" line="150"/>
        <source>%1   t = %2 s   x = %3 m   vertical exaggeration × %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/animation_frame.cpp" line="195"/>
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
        <location filename="../../ui/diagrams.cpp" line="74"/>
        <source>Efforts — contact force along the line</source>
        <translation>Esfuerzos — fuerza de contacto a lo largo de la línea</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="75"/>
        <location filename="../../ui/diagrams.cpp" line="106"/>
        <source>position of the pantograph [m]</source>
        <translation>posición del pantógrafo [m]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="75"/>
        <source>contact force [N]</source>
        <translation>fuerza de contacto [N]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="83"/>
        <source>pantograph %1 raw</source>
        <translation>pantógrafo %1 sin filtrar</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="87"/>
        <source>pantograph %1, 0–%2 Hz</source>
        <translation>pantógrafo %1, 0–%2 Hz</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="93"/>
        <source>pantograph %1, wire %2</source>
        <translation>pantógrafo %1, hilo %2</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="105"/>
        <source>Elevation — contact point height</source>
        <translation>Elevación — altura del punto de contacto</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="106"/>
        <source>height [m]</source>
        <translation>altura [m]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="111"/>
        <source>static contact wire %1</source>
        <translation>hilo de contacto %1 en reposo</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="121"/>
        <source>contact point, pantograph %1</source>
        <translation>punto de contacto, pantógrafo %1</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="129"/>
        <source>Distribution of forces in the evaluation window</source>
        <translation>Distribución de fuerzas en la ventana de evaluación</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="130"/>
        <location filename="../../ui/diagrams.cpp" line="190"/>
        <source>contact force, filtered [N]</source>
        <translation>fuerza de contacto filtrada [N]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="130"/>
        <source>probability density [1/N]</source>
        <translation>densidad de probabilidad [1/N]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="156"/>
        <source>pantograph 1, %1 samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="169"/>
        <source>normal fit: Fm %1 N, σ %2 N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="177"/>
        <source>Fm − 3σ = %1 N   Fm = %2 N   Fm + 3σ = %3 N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="188"/>
        <location filename="../../ui/diagrams.cpp" line="317"/>
        <source>Effort / elevation</source>
        <translation>Esfuerzo / elevación</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="189"/>
        <source>contact point above its static height [mm]</source>
        <translation>punto de contacto sobre su altura estática [mm]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="207"/>
        <source>pantograph %1</source>
        <translation>pantógrafo %1</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="234"/>
        <location filename="../../ui/diagrams.cpp" line="319"/>
        <source>Position / time</source>
        <translation>Posición / tiempo</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="234"/>
        <location filename="../../ui/diagrams.cpp" line="280"/>
        <source>time [s]</source>
        <translation>tiempo [s]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="235"/>
        <source>height above the datum [mm]</source>
        <translation>altura sobre la referencia [mm]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="249"/>
        <source>pantograph %1 head</source>
        <translation>pantógrafo %1, cabeza</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="250"/>
        <source>pantograph %1 mass %2</source>
        <translation>pantógrafo %1, masa %2</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="269"/>
        <source>contact wire at support x = %1 m</source>
        <translation>hilo de contacto en el apoyo x = %1 m</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="279"/>
        <source>position along the line [m]</source>
        <translation>posición a lo largo de la línea [m]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="294"/>
        <source>uplift [mm]</source>
        <translation>elevación [mm]</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="311"/>
        <source>Efforts</source>
        <translation>Esfuerzos</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="313"/>
        <source>Elevation</source>
        <translation>Elevación</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="315"/>
        <source>Distribution of forces</source>
        <translation>Distribución de fuerzas</translation>
    </message>
    <message>
        <location filename="../../ui/diagrams.cpp" line="384"/>
        <source>%1: the diagram cannot be written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../ui/main_window.cpp" line="52"/>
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
    <name>QWidget</name>
    <message>
        <source>No wire snapshots in this result (snapshot rate 0).</source>
        <translation type="vanished">Este resultado no tiene instantáneas de los hilos (frecuencia 0).</translation>
    </message>
    <message>
        <source>Elevation of the line (messenger sag schematic)</source>
        <translation type="vanished">Alzado de la línea (flecha del sustentador esquemática)</translation>
    </message>
    <message>
        <source>The loop cannot close here.</source>
        <translation type="vanished">El cuadrilátero no cierra aquí.</translation>
    </message>
</context>
<context>
    <name>catenaria::ui::ResultsWindow</name>
    <message>
        <location filename="../../ui/results_window.cpp" line="61"/>
        <source>Results</source>
        <translation type="unfinished">Resultados</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="73"/>
        <source>Statistics</source>
        <translation type="unfinished">Estadísticas</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="79"/>
        <location filename="../../ui/results_window.cpp" line="111"/>
        <source>Play</source>
        <translation type="unfinished">Reproducir</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="87"/>
        <source>vertical exaggeration × </source>
        <translation type="unfinished">exageración vertical × </translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="92"/>
        <source>Animation</source>
        <translation type="unfinished">Animación</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="96"/>
        <source>Export %1…</source>
        <translation type="unfinished">Exportar %1…</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="111"/>
        <source>Pause</source>
        <translation type="unfinished">Pausa</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="124"/>
        <source>Results — %1</source>
        <translation type="unfinished">Resultados — %1</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="149"/>
        <source>quantity</source>
        <translation type="unfinished">magnitud</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="151"/>
        <source>pantograph %1</source>
        <translation type="unfinished">pantógrafo %1</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="152"/>
        <source>criterion</source>
        <translation type="unfinished">criterio</translation>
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
        <translation type="unfinished">pérdida de contacto [%]</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="180"/>
        <source>uplift at the evaluated supports [mm]</source>
        <translation type="unfinished">elevación en los apoyos evaluados [mm]</translation>
    </message>
    <message>
        <location filename="../../ui/results_window.cpp" line="192"/>
        <source>Export diagram</source>
        <translation type="unfinished">Exportar diagrama</translation>
    </message>
</context>
<context>
    <name>catenaria::ui::CaseEditor</name>
    <message>
        <source>General</source>
        <translation type="vanished">General</translation>
    </message>
    <message>
        <source>Line</source>
        <translation type="vanished">Línea</translation>
    </message>
    <message>
        <source>Pantographs</source>
        <translation type="vanished">Pantógrafos</translation>
    </message>
    <message>
        <source>Operation</source>
        <translation type="vanished">Explotación</translation>
    </message>
    <message>
        <source>Solver</source>
        <translation type="vanished">Cálculo</translation>
    </message>
    <message>
        <source>Evaluation</source>
        <translation type="vanished">Evaluación</translation>
    </message>
    <message>
        <source>A description good enough to find this calculation again.</source>
        <translation type="vanished">Una descripción que permita volver a encontrar este cálculo.</translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="vanished">Nombre</translation>
    </message>
    <message>
        <source>Description</source>
        <translation type="vanished">Descripción</translation>
    </message>
    <message>
        <source>Catenary</source>
        <translation type="vanished">Catenaria</translation>
    </message>
    <message>
        <source>Contact wire tension</source>
        <translation type="vanished">Tensión del hilo de contacto</translation>
    </message>
    <message>
        <source>Messenger wire tension</source>
        <translation type="vanished">Tensión del sustentador</translation>
    </message>
    <message>
        <source>Rayleigh α</source>
        <translation type="vanished">Rayleigh α</translation>
    </message>
    <message>
        <source>Rayleigh β</source>
        <translation type="vanished">Rayleigh β</translation>
    </message>
    <message>
        <source>length [m]</source>
        <translation type="vanished">longitud [m]</translation>
    </message>
    <message>
        <source>CW height [m]</source>
        <translation type="vanished">altura HC [m]</translation>
    </message>
    <message>
        <source>encumbrance [m]</source>
        <translation type="vanished">altura de catenaria [m]</translation>
    </message>
    <message>
        <source>pre-sag [m]</source>
        <translation type="vanished">flecha previa [m]</translation>
    </message>
    <message>
        <source>droppers: positions [m]</source>
        <translation type="vanished">péndolas: posiciones [m]</translation>
    </message>
    <message>
        <source>steady arm: mass [kg], stiffness [N/m]</source>
        <translation type="vanished">brazo de atirantado: masa [kg], rigidez [N/m]</translation>
    </message>
    <message>
        <source>messenger support [N/m]</source>
        <translation type="vanished">apoyo del sustentador [N/m]</translation>
    </message>
    <message>
        <source>fixed</source>
        <translation type="vanished">fijo</translation>
    </message>
    <message>
        <source>pantograph</source>
        <translation type="vanished">pantógrafo</translation>
    </message>
    <message>
        <source>offset [m]</source>
        <translation type="vanished">distancia [m]</translation>
    </message>
    <message>
        <source>masses [kg]</source>
        <translation type="vanished">masas [kg]</translation>
    </message>
    <message>
        <source>springs [N/m]</source>
        <translation type="vanished">muelles [N/m]</translation>
    </message>
    <message>
        <source>dampers [N·s/m]</source>
        <translation type="vanished">amortiguadores [N·s/m]</translation>
    </message>
    <message>
        <source>static force [N]</source>
        <translation type="vanished">fuerza estática [N]</translation>
    </message>
    <message>
        <source>Use for the selected pantograph</source>
        <translation type="vanished">Usar para el pantógrafo seleccionado</translation>
    </message>
    <message>
        <source>From the catalogue:</source>
        <translation type="vanished">Del catálogo:</translation>
    </message>
    <message>
        <source>Add a pantograph like the last one</source>
        <translation type="vanished">Añadir un pantógrafo como el último</translation>
    </message>
    <message>
        <source>Remove the last pantograph</source>
        <translation type="vanished">Quitar el último pantógrafo</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="vanished">Velocidad</translation>
    </message>
    <message>
        <source>Leading pantograph from</source>
        <translation type="vanished">Pantógrafo delantero desde</translation>
    </message>
    <message>
        <source>to</source>
        <translation type="vanished">hasta</translation>
    </message>
    <message>
        <source>implicit (Newmark / HHT-α)</source>
        <translation type="vanished">implícito (Newmark / HHT-α)</translation>
    </message>
    <message>
        <source>explicit (central differences)</source>
        <translation type="vanished">explícito (diferencias centrales)</translation>
    </message>
    <message>
        <source>automatic (0.9 × stable step)</source>
        <translation type="vanished">automático (0,9 × paso estable)</translation>
    </message>
    <message>
        <source>stable step of the explicit integrator: not computed</source>
        <translation type="vanished">paso estable del integrador explícito: sin calcular</translation>
    </message>
    <message>
        <source>Compute the stable step</source>
        <translation type="vanished">Calcular el paso estable</translation>
    </message>
    <message>
        <source>penalty</source>
        <translation type="vanished">penalización</translation>
    </message>
    <message>
        <source>Lagrange multipliers</source>
        <translation type="vanished">multiplicadores de Lagrange</translation>
    </message>
    <message>
        <source>every step</source>
        <translation type="vanished">cada paso</translation>
    </message>
    <message>
        <source>Integrator</source>
        <translation type="vanished">Integrador</translation>
    </message>
    <message>
        <source>Maximum element length</source>
        <translation type="vanished">Longitud máxima de elemento</translation>
    </message>
    <message>
        <source>Time step</source>
        <translation type="vanished">Paso de tiempo</translation>
    </message>
    <message>
        <source>Contact</source>
        <translation type="vanished">Contacto</translation>
    </message>
    <message>
        <source>Penalty stiffness</source>
        <translation type="vanished">Rigidez de penalización</translation>
    </message>
    <message>
        <source>HHT α (0 = average acceleration)</source>
        <translation type="vanished">HHT α (0 = aceleración media)</translation>
    </message>
    <message>
        <source>Wire snapshots (animation)</source>
        <translation type="vanished">Instantáneas de los hilos (animación)</translation>
    </message>
    <message>
        <source>Output sampling of heights and uplifts</source>
        <translation type="vanished">Muestreo de alturas y elevaciones</translation>
    </message>
    <message>
        <source>stable step of the explicit integrator: %1 ms</source>
        <translation type="vanished">paso estable del integrador explícito: %1 ms</translation>
    </message>
    <message>
        <source>Evaluation window from</source>
        <translation type="vanished">Ventana de evaluación desde</translation>
    </message>
    <message>
        <source>Low-pass filter (4th-order Butterworth, zero phase)</source>
        <translation type="vanished">Filtro paso bajo (Butterworth de 4.º orden, fase nula)</translation>
    </message>
    <message>
        <source>Cannot run: %1</source>
        <translation type="vanished">No se puede calcular: %1</translation>
    </message>
</context>
<context>
    <name>catenaria::ui::LinkageDialog</name>
    <message>
        <source>Linkage study — the pantograph&apos;s four-bar frame</source>
        <translation type="vanished">Estudio del mecanismo — el cuadrilátero articulado del pantógrafo</translation>
    </message>
    <message>
        <source>Working height y_D</source>
        <translation type="vanished">Altura de trabajo y_D</translation>
    </message>
    <message>
        <source>Save the equivalent pantograph to the catalogue</source>
        <translation type="vanished">Guardar el pantógrafo equivalente en el catálogo</translation>
    </message>
</context>
<context>
    <name>catenaria::ui::MainWindow</name>
    <message>
        <source>Run</source>
        <translation type="vanished">Calcular</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="vanished">Cancelar</translation>
    </message>
    <message>
        <source>ready</source>
        <translation type="vanished">listo</translation>
    </message>
    <message>
        <source>x = %1 m — %2 % — about %3 s left</source>
        <translation type="vanished">x = %1 m — %2 % — quedan unos %3 s</translation>
    </message>
    <message>
        <source>done in %1 s</source>
        <translation type="vanished">hecho en %1 s</translation>
    </message>
    <message>
        <source>Run finished: Fm %1 N, σ %2 N.</source>
        <translation type="vanished">Cálculo terminado: Fm %1 N, σ %2 N.</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation type="vanished">cancelado</translation>
    </message>
    <message>
        <source>Run cancelled; the case and the catalogue are as they were.</source>
        <translation type="vanished">Cálculo cancelado; el caso y el catálogo siguen como estaban.</translation>
    </message>
    <message>
        <source>failed</source>
        <translation type="vanished">fallido</translation>
    </message>
    <message>
        <source>The run failed: %1</source>
        <translation type="vanished">El cálculo falló: %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="vanished">&amp;Archivo</translation>
    </message>
    <message>
        <source>&amp;New case</source>
        <translation type="vanished">&amp;Nuevo caso</translation>
    </message>
    <message>
        <source>&amp;Open case…</source>
        <translation type="vanished">&amp;Abrir caso…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation type="vanished">&amp;Guardar</translation>
    </message>
    <message>
        <source>Save &amp;as…</source>
        <translation type="vanished">Guardar &amp;como…</translation>
    </message>
    <message>
        <source>&amp;Recent cases</source>
        <translation type="vanished">Casos &amp;recientes</translation>
    </message>
    <message>
        <source>&amp;Import case…</source>
        <translation type="vanished">&amp;Importar caso…</translation>
    </message>
    <message>
        <source>&amp;Export case…</source>
        <translation type="vanished">&amp;Exportar caso…</translation>
    </message>
    <message>
        <source>Export &amp;report…</source>
        <translation type="vanished">Exportar &amp;informe…</translation>
    </message>
    <message>
        <source>Export &amp;video…</source>
        <translation type="vanished">Exportar &amp;vídeo…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="vanished">&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="vanished">&amp;Edición</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="vanished">&amp;Deshacer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="vanished">&amp;Rehacer</translation>
    </message>
    <message>
        <source>Cu&amp;t</source>
        <translation type="vanished">Cor&amp;tar</translation>
    </message>
    <message>
        <source>&amp;Copy</source>
        <translation type="vanished">&amp;Copiar</translation>
    </message>
    <message>
        <source>&amp;Paste</source>
        <translation type="vanished">&amp;Pegar</translation>
    </message>
    <message>
        <source>&amp;Catalogue</source>
        <translation type="vanished">&amp;Catálogo</translation>
    </message>
    <message>
        <source>&amp;Reports</source>
        <translation type="vanished">&amp;Informes</translation>
    </message>
    <message>
        <source>Catalogue listing (PDF)…</source>
        <translation type="vanished">Listado del catálogo (PDF)…</translation>
    </message>
    <message>
        <source>Catalogue listing</source>
        <translation type="vanished">Listado del catálogo</translation>
    </message>
    <message>
        <source>Wrote %1 (%2 pages).</source>
        <translation type="vanished">Escrito %1 (%2 páginas).</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation type="vanished">&amp;Utilidades</translation>
    </message>
    <message>
        <source>&amp;Linkage study…</source>
        <translation type="vanished">Estudio del &amp;mecanismo…</translation>
    </message>
    <message>
        <source>&amp;Check the catalogue</source>
        <translation type="vanished">&amp;Comprobar el catálogo</translation>
    </message>
    <message>
        <source>&amp;Back up the catalogue…</source>
        <translation type="vanished">Copia de &amp;seguridad del catálogo…</translation>
    </message>
    <message>
        <source>C&amp;ompact the catalogue</source>
        <translation type="vanished">C&amp;ompactar el catálogo</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="vanished">A&amp;yuda</translation>
    </message>
    <message>
        <source>&amp;About Catenaria</source>
        <translation type="vanished">&amp;Acerca de Catenaria</translation>
    </message>
    <message>
        <source>Main</source>
        <translation type="vanished">Principal</translation>
    </message>
    <message>
        <source>Opened %1; last result: Fm %2 N.</source>
        <translation type="vanished">Abierto %1; último resultado: Fm %2 N.</translation>
    </message>
    <message>
        <source>Opened %1.</source>
        <translation type="vanished">Abierto %1.</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation type="vanished">Guardado %1.</translation>
    </message>
    <message>
        <source>Save as</source>
        <translation type="vanished">Guardar como</translation>
    </message>
    <message>
        <source>Name of the new case</source>
        <translation type="vanished">Nombre del caso nuevo</translation>
    </message>
    <message>
        <source> (variant)</source>
        <translation type="vanished"> (variante)</translation>
    </message>
    <message>
        <source>Cannot run: %1</source>
        <translation type="vanished">No se puede calcular: %1</translation>
    </message>
    <message>
        <source>starting…</source>
        <translation type="vanished">empezando…</translation>
    </message>
    <message>
        <source>Open a case</source>
        <translation type="vanished">Abrir un caso</translation>
    </message>
    <message>
        <source>Filter by name or description…</source>
        <translation type="vanished">Filtrar por nombre o descripción…</translation>
    </message>
    <message>
        <source>name</source>
        <translation type="vanished">nombre</translation>
    </message>
    <message>
        <source>description</source>
        <translation type="vanished">descripción</translation>
    </message>
    <message>
        <source>modified</source>
        <translation type="vanished">modificado</translation>
    </message>
    <message>
        <source>last result</source>
        <translation type="vanished">último resultado</translation>
    </message>
    <message>
        <source>Duplicate as a variant</source>
        <translation type="vanished">Duplicar como variante</translation>
    </message>
    <message>
        <source>Catalogue — %1</source>
        <translation type="vanished">Catálogo — %1</translation>
    </message>
    <message>
        <source>New row</source>
        <translation type="vanished">Fila nueva</translation>
    </message>
    <message>
        <source>Delete the selected row</source>
        <translation type="vanished">Borrar la fila seleccionada</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation type="vanished">No guardado: %1</translation>
    </message>
    <message>
        <source>Import case</source>
        <translation type="vanished">Importar caso</translation>
    </message>
    <message>
        <source>Case files (*.json)</source>
        <translation type="vanished">Ficheros de caso (*.json)</translation>
    </message>
    <message>
        <source>Import</source>
        <translation type="vanished">Importar</translation>
    </message>
    <message>
        <source>Export case</source>
        <translation type="vanished">Exportar caso</translation>
    </message>
    <message>
        <source>Run the case first: the report describes a result.</source>
        <translation type="vanished">Calcule antes el caso: el informe describe un resultado.</translation>
    </message>
    <message>
        <source>Export report</source>
        <translation type="vanished">Exportar informe</translation>
    </message>
    <message>
        <source>Run the case first: the video shows a result.</source>
        <translation type="vanished">Calcule antes el caso: el vídeo muestra un resultado.</translation>
    </message>
    <message>
        <source>Export video</source>
        <translation type="vanished">Exportar vídeo</translation>
    </message>
    <message>
        <source>Encoding the video…</source>
        <translation type="vanished">Codificando el vídeo…</translation>
    </message>
    <message>
        <source>Wrote %1 (%2 frames).</source>
        <translation type="vanished">Escrito %1 (%2 fotogramas).</translation>
    </message>
    <message>
        <source>The catalogue is sound.</source>
        <translation type="vanished">El catálogo está bien.</translation>
    </message>
    <message>
        <source>Back up the catalogue</source>
        <translation type="vanished">Copia de seguridad del catálogo</translation>
    </message>
    <message>
        <source>Backed up to %1.</source>
        <translation type="vanished">Copia en %1.</translation>
    </message>
    <message>
        <source>The catalogue is compacted.</source>
        <translation type="vanished">El catálogo está compactado.</translation>
    </message>
    <message>
        <source>About Catenaria</source>
        <translation type="vanished">Acerca de Catenaria</translation>
    </message>
    <message>
        <source>none</source>
        <translation type="vanished">ninguno</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation type="vanished">Cambios sin guardar</translation>
    </message>
    <message>
        <source>The case %1 has unsaved changes. Save them?</source>
        <translation type="vanished">El caso %1 tiene cambios sin guardar. ¿Guardarlos?</translation>
    </message>
</context>
<context>
    <name>catenaria::ui::ResultsWindow</name>
    <message>
        <source>Results</source>
        <translation type="vanished">Resultados</translation>
    </message>
    <message>
        <source>Statistics</source>
        <translation type="vanished">Estadísticas</translation>
    </message>
    <message>
        <source>Play</source>
        <translation type="vanished">Reproducir</translation>
    </message>
    <message>
        <source>vertical exaggeration × </source>
        <translation type="vanished">exageración vertical × </translation>
    </message>
    <message>
        <source>Animation</source>
        <translation type="vanished">Animación</translation>
    </message>
    <message>
        <source>Export %1…</source>
        <translation type="vanished">Exportar %1…</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="vanished">Pausa</translation>
    </message>
    <message>
        <source>Results — %1</source>
        <translation type="vanished">Resultados — %1</translation>
    </message>
    <message>
        <source>quantity</source>
        <translation type="vanished">magnitud</translation>
    </message>
    <message>
        <source>pantograph %1</source>
        <translation type="vanished">pantógrafo %1</translation>
    </message>
    <message>
        <source>criterion</source>
        <translation type="vanished">criterio</translation>
    </message>
    <message>
        <source>loss of contact [%]</source>
        <translation type="vanished">pérdida de contacto [%]</translation>
    </message>
    <message>
        <source>uplift at the evaluated supports [mm]</source>
        <translation type="vanished">elevación en los apoyos evaluados [mm]</translation>
    </message>
    <message>
        <source>Export diagram</source>
        <translation type="vanished">Exportar diagrama</translation>
    </message>
</context>
</TS>
